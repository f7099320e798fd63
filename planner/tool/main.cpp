// grasp-tool: off-line planner tools. Each subcommand lives in its own file
// and is listed in kCommands.
#include <cstdio>
#include <span>
#include <string_view>

int run_quality_command(std::span<char*> arguments);  // quality_command.cpp
int run_plan_command(std::span<char*> arguments);     // plan_command.cpp
int run_bench_command(std::span<char*> arguments);    // bench_command.cpp

namespace {

struct Command {
  std::string_view name;
  std::string_view summary;
  int (*run)(std::span<char*> arguments);
};

// Subcommands land here as their issues are done.
constexpr Command kCommands[] = {
    {"quality", "epsilon, volume and closure of a contact set (JSON)", run_quality_command},
    {"plan", "run the on-line planner for a hand and an object (JSON)", run_plan_command},
    {"bench", "measure the planner on this machine (JSON with --json)", run_bench_command},
};

void print_usage(std::FILE* stream) {
  std::fputs(
      "usage: grasp-tool <command> [options]\n"
      "\n"
      "Off-line tools for the interactive grasp planner.\n"
      "\n"
      "commands:\n",
      stream);
  for (const Command& command : kCommands) {
    if (command.run != nullptr) {
      std::fprintf(stream, "  %-10.*s %.*s\n", static_cast<int>(command.name.size()),
                   command.name.data(), static_cast<int>(command.summary.size()),
                   command.summary.data());
    }
  }
}

}  // namespace

int main(int argc, char** argv) {
  std::span<char*> arguments(argv, static_cast<std::size_t>(argc));
  if (arguments.size() < 2) {
    print_usage(stderr);
    return 2;
  }
  const std::string_view name = arguments[1];
  if (name == "--help" || name == "-h" || name == "help") {
    print_usage(stdout);
    return 0;
  }
  for (const Command& command : kCommands) {
    if (command.run != nullptr && command.name == name) {
      return command.run(arguments.subspan(2));
    }
  }
  std::fprintf(stderr, "grasp-tool: unknown command '%.*s'\n\n", static_cast<int>(name.size()),
               name.data());
  print_usage(stderr);
  return 2;
}
