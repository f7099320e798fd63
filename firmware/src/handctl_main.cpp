// handctl: the controller for the real hand (composition root for hardware).
// A table of subcommands; each bring-up tool lives in src/tools/.
#include <array>
#include <cstdio>
#include <span>
#include <string_view>
#include <vector>

#include "allocation_counter/allocation_counter.hpp"
#include "firmware/handctl_run.hpp"
#include "tools/tools.hpp"

namespace {

// handctl links the malloc-counting interposer; --count-allocations reads it.
int run_controller(std::span<const std::string_view> arguments) {
  return firmware::handctl_run(arguments, &allocation_counter::thread_allocation_count);
}

struct Subcommand {
  std::string_view name;
  std::string_view summary;
  int (*run)(std::span<const std::string_view> arguments);  // nullptr: not in this build
};

constexpr std::array<Subcommand, 5> kSubcommands{{
    {"run", "--config FILE.yaml [--best-effort]   the real controller", run_controller},
    {"tracker-echo", "--port DEVICE ...                   print Flock of Birds records",
     tools::tracker_echo},
    {"can-probe", "--can IFACE                         wake and list the pucks", tools::can_probe},
    {"hand", "--can IFACE init|open|close|move     one-off hand commands", tools::hand_command},
    {"latency", "--config FILE.yaml [--duration-s S]  RT loop wake-up latency, no devices",
     tools::latency},
}};

void print_usage(std::FILE* stream) {
  std::fputs(
      "usage: handctl <command> [options]   (handctl <command> --help for details)\n"
      "\n"
      "The interactive grasping controller for the Barrett hand.\n"
      "\n"
      "commands:\n",
      stream);
  for (const Subcommand& command : kSubcommands) {
    std::fprintf(stream, "  %-13.*s %.*s%s\n", static_cast<int>(command.name.size()),
                 command.name.data(), static_cast<int>(command.summary.size()),
                 command.summary.data(), command.run == nullptr ? "  (not implemented yet)" : "");
  }
}

}  // namespace

int main(int argc, char** argv) {
  const std::span<char*> raw(argv, static_cast<std::size_t>(argc));
  if (raw.size() < 2) {
    print_usage(stderr);
    return 2;
  }
  const std::string_view name = raw[1];
  if (name == "--help" || name == "-h" || name == "help") {
    print_usage(stdout);
    return 0;
  }
  const std::vector<std::string_view> arguments(raw.begin() + 2, raw.end());
  for (const Subcommand& command : kSubcommands) {
    if (command.name == name) {
      if (command.run == nullptr) {
        std::fprintf(stderr, "handctl: command '%.*s' is not available in this build\n\n",
                     static_cast<int>(name.size()), name.data());
        print_usage(stderr);
        return 2;
      }
      return command.run(arguments);
    }
  }
  std::fprintf(stderr, "handctl: unknown command '%.*s'\n\n", static_cast<int>(name.size()),
               name.data());
  print_usage(stderr);
  return 2;
}
