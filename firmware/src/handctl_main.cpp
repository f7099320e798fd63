// handctl: the controller for the real hand (composition root for hardware).
// A table of commands; each bring-up tool lives in src/tools/.
#include <array>
#include <span>
#include <string_view>

#include "allocation_counter/allocation_counter.hpp"
#include "cli/command_line.hpp"
#include "firmware/handctl_run.hpp"
#include "tools/tools.hpp"

namespace {

// handctl links the malloc-counting interposer; --count-allocations reads it.
int run_controller(std::span<const std::string_view> arguments) {
  return firmware::handctl_run(arguments, &allocation_counter::thread_allocation_count);
}

constexpr std::array<cli::Command, 5> kCommands{{
    {"run", "the real controller (--config FILE.yaml)", run_controller},
    {"tracker-echo", "print Flock of Birds records (--port DEVICE)", tools::tracker_echo},
    {"can-probe", "wake and list the pucks (--can IFACE)", tools::can_probe},
    {"hand", "one-off hand commands (--can IFACE init|open|close|move)", tools::hand_command},
    {"latency", "RT loop wake-up latency, no devices (--config FILE.yaml)", tools::latency},
}};

}  // namespace

int main(int argc, char** argv) {
  return cli::run_program("handctl", "The interactive grasping controller for the Barrett hand.",
                          kCommands, argc, argv);
}
