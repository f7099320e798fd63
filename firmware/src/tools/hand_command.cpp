// handctl hand: one-off bench commands (init = HI, open, close, move
// DOF=rad,...) after waking and checking the four pucks.
#include <array>
#include <cstdio>
#include <numbers>
#include <string>
#include <utility>
#include <vector>

#include "drivers/barrett/conversions.hpp"
#include "drivers/barrett/hand_setup.hpp"
#include "firmware/can_bringup_tools.hpp"
#include "tools/command_line.hpp"

namespace firmware {
namespace {

namespace barrett = drivers::barrett;
using tools::kExitFailure;
using tools::kExitOk;
using tools::kExitUsage;
using tools::OptionSpec;

constexpr std::string_view kUsage =
    "usage: handctl hand --can IFACE|cannelloni:REMOTE_PORT[:LOCAL_PORT] ACTION\n"
    "ACTION: init                 HI: fingers, then the spread\n"
    "        open | close         all fingers to OT / CT\n"
    "        move DOF=rad,...     DOF f1, f2, f3 (inner link, 0..2.443 rad) or spread\n"
    "                             (0..3.1416 rad); e.g. move f1=1.0,spread=0.5\n";

constexpr std::array<OptionSpec, 3> kOptions{
    {{"--can", true}, {"--verbose", false}, {"--help", false}}};

constexpr double kFingerMaxRad = 140.0 * std::numbers::pi / 180.0;
constexpr double kSpreadMaxRad = std::numbers::pi;

int usage_error(std::FILE* err, const std::string& message) {
  std::fprintf(err, "handctl hand: %s\n%s", message.c_str(), std::string(kUsage).c_str());
  return kExitUsage;
}

// "f1=1.0,spread=0.5" -> motor-count targets; error names the bad piece.
bool parse_move_targets(std::string_view text,
                        std::vector<std::pair<barrett::Puck, std::int32_t>>& targets,
                        std::string& error) {
  const barrett::JointConversion conversion{};
  while (!text.empty()) {
    const auto comma = text.find(',');
    const std::string_view item = text.substr(0, comma);
    text = comma == std::string_view::npos ? std::string_view() : text.substr(comma + 1);
    const auto equals = item.find('=');
    if (equals == std::string_view::npos) {
      error = "move: '" + std::string(item) + "' is not DOF=rad";
      return false;
    }
    const std::string_view dof = item.substr(0, equals);
    const auto value =
        tools::parse_double("move " + std::string(dof), item.substr(equals + 1), error);
    if (!value) {
      return false;
    }
    barrett::Puck puck{};
    double max_rad = kFingerMaxRad;
    if (dof == "f1") {
      puck = barrett::Puck::f1;
    } else if (dof == "f2") {
      puck = barrett::Puck::f2;
    } else if (dof == "f3") {
      puck = barrett::Puck::f3;
    } else if (dof == "spread") {
      puck = barrett::Puck::spread;
      max_rad = kSpreadMaxRad;
    } else {
      error = "move: unknown DOF '" + std::string(dof) + "' (f1, f2, f3, spread)";
      return false;
    }
    if (*value < 0.0 || *value > max_rad) {
      error = "move: " + std::string(dof) + "=" + std::to_string(*value) + " is outside 0.." +
              std::to_string(max_rad) + " rad";
      return false;
    }
    for (const auto& existing : targets) {
      if (existing.first == puck) {
        error = "move: DOF '" + std::string(dof) + "' given twice";
        return false;
      }
    }
    const std::int32_t counts = puck == barrett::Puck::spread
                                    ? barrett::spread_counts_from_rad(*value, conversion)
                                    : barrett::finger_counts_from_inner_rad(*value, conversion);
    targets.emplace_back(puck, counts);
  }
  if (targets.empty()) {
    error = "move needs DOF=rad,...";
    return false;
  }
  return true;
}

}  // namespace

int hand_tool(std::span<const std::string_view> arguments, hal::Clock& clock,
              const CanBusOpener& open_bus, ToolOutput output) {
  std::string error;
  const auto parsed = tools::parse_arguments(arguments, kOptions, error);
  if (!parsed) {
    return usage_error(output.err, error);
  }
  if (parsed->has_flag("--help")) {
    std::fputs(std::string(kUsage).c_str(), output.out);
    return kExitOk;
  }
  if (!parsed->value("--can")) {
    return usage_error(output.err, "option '--can' is required");
  }
  const auto& positionals = parsed->positionals;
  if (positionals.empty()) {
    return usage_error(output.err, "an action is required (init, open, close, move)");
  }
  const std::string& action = positionals[0];
  std::vector<std::pair<barrett::Puck, std::int32_t>> targets;
  if (action == "move") {
    if (positionals.size() != 2) {
      return usage_error(output.err, "move takes one argument DOF=rad,...");
    }
    if (!parse_move_targets(positionals[1], targets, error)) {
      return usage_error(output.err, error);
    }
  } else if (action == "init" || action == "open" || action == "close") {
    if (positionals.size() != 1) {
      return usage_error(output.err, "unexpected argument '" + positionals[1] + "'");
    }
  } else {
    return usage_error(output.err, "unknown action '" + action + "'");
  }

  hal::CanBus* bus = open_bus(*parsed->value("--can"), error);
  if (bus == nullptr) {
    std::fprintf(output.err, "handctl hand: %s\n", error.c_str());
    return kExitFailure;
  }
  const bool verbose = parsed->has_flag("--verbose");
  barrett::HandSetup setup(
      *bus, clock, {}, [verbose, &output](const barrett::SetupProgress& progress) {
        if (verbose || progress.status != hal::Status::ok) {
          const std::string_view step = barrett::to_string(progress.step);
          const std::string_view status = hal::to_string(progress.status);
          std::fprintf(output.err, "  %.*s node %u: %.*s (%.*s)\n", static_cast<int>(step.size()),
                       step.data(), progress.node, static_cast<int>(progress.detail.size()),
                       progress.detail.data(), static_cast<int>(status.size()), status.data());
        }
      });
  std::vector<barrett::NodeInfo> found;
  std::string problem;
  if (setup.bring_up(found, problem) != hal::Status::ok) {
    std::fprintf(output.err, "handctl hand: hand incomplete: %s\n", problem.c_str());
    return kExitFailure;
  }
  hal::Status status = hal::Status::ok;
  if (action == "init") {
    status = setup.initialise_hand();
  } else if (action == "open") {
    status = setup.open_hand();
  } else if (action == "close") {
    status = setup.close_hand();
  } else {
    status = setup.move_to(targets);
  }
  const std::string_view status_text = hal::to_string(status);
  std::fprintf(output.out, "hand %s: %.*s\n", action.c_str(), static_cast<int>(status_text.size()),
               status_text.data());
  return status == hal::Status::ok ? kExitOk : kExitFailure;
}

}  // namespace firmware
