// handctl can-probe: wakes and enumerates the pucks and prints each node's
// ID, role, firmware version and status; exit 1 if the hand is incomplete.
#include <cstdio>
#include <optional>
#include <string>
#include <vector>

#include "cli/command_line.hpp"
#include "drivers/barrett/hand_setup.hpp"
#include "firmware/can_bringup_tools.hpp"
#include "tools/can_bus_option.hpp"

namespace firmware {
namespace {

// nullopt: parsed; else the exit code.
std::optional<int> parse_options(std::span<const std::string_view> arguments, std::string& can,
                                 bool& verbose, ToolOutput output) {
  cli::CommandLine command_line(
      "handctl can-probe",
      "Wakes the hand's pucks (STAT=2), lists every node that answers on IDs 1..31\n"
      "and exits 1 unless F1, F2, F3 and the spread (nodes 11-14) are all present,\n"
      "READY and report ROLE BHAND.");
  add_can_bus_option(command_line.app(), can);
  command_line.app().add_flag("--verbose", verbose, "print every bring-up step");
  return command_line.parse(arguments, {output.out, output.err});
}

std::string_view node_name(std::uint8_t node) {
  switch (node) {
    case drivers::barrett::kNodeF1:
      return "F1";
    case drivers::barrett::kNodeF2:
      return "F2";
    case drivers::barrett::kNodeF3:
      return "F3";
    case drivers::barrett::kNodeSpread:
      return "spread";
    case 10:
      return "safety";
    case 8:
      return "force-torque";
    default:
      return "other";
  }
}

std::string_view stat_name(std::int32_t stat) {
  switch (stat) {
    case drivers::barrett::kStatReset:
      return "RESET (Monitor)";
    case drivers::barrett::kStatReady:
      return "READY";
    default:
      return "?";
  }
}

}  // namespace

int can_probe_tool(std::span<const std::string_view> arguments, hal::Clock& clock,
                   const CanBusOpener& open_bus, ToolOutput output) {
  std::string can;
  bool verbose = false;
  if (const std::optional<int> exit_code = parse_options(arguments, can, verbose, output)) {
    return *exit_code;
  }
  std::string error;
  hal::CanBus* bus = open_bus(can, error);
  if (bus == nullptr) {
    std::fprintf(output.err, "handctl can-probe: %s\n", error.c_str());
    return cli::kExitFailure;
  }
  drivers::barrett::HandSetup setup(
      *bus, clock, {}, [verbose, &output](const drivers::barrett::SetupProgress& progress) {
        if (verbose || progress.status != hal::Status::ok) {
          const std::string_view step = drivers::barrett::to_string(progress.step);
          const std::string_view status = hal::to_string(progress.status);
          std::fprintf(output.err, "  %.*s node %u: %.*s (%.*s)\n", static_cast<int>(step.size()),
                       step.data(), progress.node, static_cast<int>(progress.detail.size()),
                       progress.detail.data(), static_cast<int>(status.size()), status.data());
        }
      });
  std::vector<drivers::barrett::NodeInfo> found;
  std::string problem;
  const hal::Status status = setup.bring_up(found, problem);
  std::fprintf(output.out, "%-5s %-13s %-8s %-6s %-6s %-16s %s\n", "node", "name", "role", "vers",
               "cts", "stat", "options");
  for (const auto& node : found) {
    const std::string_view name = node_name(node.node);
    const std::string_view stat = stat_name(node.stat);
    std::fprintf(output.out, "%-5u %-13.*s 0x%04x   %-6d %-6d %d %-14.*s %s%s%s\n", node.node,
                 static_cast<int>(name.size()), name.data(),
                 static_cast<unsigned>(node.role < 0 ? 0 : node.role), node.vers, node.cts,
                 node.stat, static_cast<int>(stat.size()), stat.data(),
                 node.is_bhand() ? "BHAND" : "", node.has_strain_gauge() ? " strain-gauge" : "",
                 node.has_tactile() ? " tactile" : "");
  }
  const hal::CanCounters counters = bus->counters();
  std::fprintf(output.out,
               "# bus frames_tx %llu frames_rx %llu error_frames %llu bus_off_events %llu\n",
               static_cast<unsigned long long>(counters.frames_tx),
               static_cast<unsigned long long>(counters.frames_rx),
               static_cast<unsigned long long>(counters.error_frames),
               static_cast<unsigned long long>(counters.bus_off_events));
  if (status != hal::Status::ok) {
    std::fprintf(output.out, "hand incomplete: %s\n", problem.c_str());
    return cli::kExitFailure;
  }
  std::fprintf(output.out, "hand complete: F1, F2, F3 and spread answer (VERS %d)\n",
               setup.hand_table().firmware_version());
  return cli::kExitOk;
}

}  // namespace firmware
