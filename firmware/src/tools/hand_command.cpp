// handctl hand: one-off bench commands (init = HI, open, close, move
// DOF=rad,...) after waking and checking the four pucks.
#include <cstdio>
#include <numbers>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "cli/command_line.hpp"
#include "cli/validators.hpp"
#include "drivers/barrett/conversions.hpp"
#include "drivers/barrett/hand_setup.hpp"
#include "firmware/can_bringup_tools.hpp"
#include "tools/can_bus_option.hpp"

namespace firmware {
namespace {

namespace barrett = drivers::barrett;
constexpr double kFingerMaxRad = 140.0 * std::numbers::pi / 180.0;
constexpr double kSpreadMaxRad = std::numbers::pi;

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
    const std::string_view number = item.substr(equals + 1);
    const std::optional<double> value = cli::parse_number(number);
    if (!value) {
      error = "option 'move " + std::string(dof) + "': '" + std::string(number) +
              "' is not a finite number";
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

struct HandOptions {
  std::string can;
  bool verbose = false;
  std::string action;
  std::vector<std::pair<barrett::Puck, std::int32_t>> targets;  // move's
};

// nullopt: parsed; else the exit code.
std::optional<int> parse_options(std::span<const std::string_view> arguments, HandOptions& options,
                                 ToolOutput output) {
  cli::CommandLine command_line(
      "handctl hand", "One-off bench commands, after waking and checking the four pucks.");
  CLI::App& app = command_line.app();
  add_can_bus_option(app, options.can);
  app.add_flag("--verbose", options.verbose, "print every bring-up step");
  app.add_option("ACTION", options.action,
                 "init: HI, the fingers, then the spread\n"
                 "open | close: all fingers to OT / CT\n"
                 "move: to the TARGETS")
      ->required()
      ->type_name("")
      ->check(cli::one_of({"init", "open", "close", "move"}));
  std::string targets;
  const CLI::Option* targets_option = app.add_option("TARGETS", targets,
                                                     "move's DOF=rad,...: f1, f2, f3 (inner link,\n"
                                                     "0..2.443 rad) or spread (0..3.1416 rad);\n"
                                                     "e.g. move f1=1.0,spread=0.5")
                                          ->type_name("");
  const cli::Streams streams{output.out, output.err};
  if (const std::optional<int> exit_code = command_line.parse(arguments, streams)) {
    return exit_code;
  }
  if (options.action != "move") {
    if (targets_option->count() > 0) {
      return command_line.usage_error("unexpected argument '" + targets + "'", streams);
    }
    return std::nullopt;
  }
  if (targets_option->count() == 0) {
    return command_line.usage_error("move takes one argument DOF=rad,...", streams);
  }
  std::string error;
  if (!parse_move_targets(targets, options.targets, error)) {
    return command_line.usage_error(error, streams);
  }
  return std::nullopt;
}

}  // namespace

int hand_tool(std::span<const std::string_view> arguments, hal::Clock& clock,
              const CanBusOpener& open_bus, ToolOutput output) {
  HandOptions options;
  if (const std::optional<int> exit_code = parse_options(arguments, options, output)) {
    return *exit_code;
  }
  const std::string& action = options.action;
  std::string error;
  hal::CanBus* bus = open_bus(options.can, error);
  if (bus == nullptr) {
    std::fprintf(output.err, "handctl hand: %s\n", error.c_str());
    return cli::kExitFailure;
  }
  const bool verbose = options.verbose;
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
    return cli::kExitFailure;
  }
  hal::Status status = hal::Status::ok;
  if (action == "init") {
    status = setup.initialise_hand();
  } else if (action == "open") {
    status = setup.open_hand();
  } else if (action == "close") {
    status = setup.close_hand();
  } else {
    status = setup.move_to(options.targets);
  }
  const std::string_view status_text = hal::to_string(status);
  std::fprintf(output.out, "hand %s: %.*s\n", action.c_str(), static_cast<int>(status_text.size()),
               status_text.data());
  return status == hal::Status::ok ? cli::kExitOk : cli::kExitFailure;
}

}  // namespace firmware
