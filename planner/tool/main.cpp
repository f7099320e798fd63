// grasp-tool: off-line planner tools. Each command lives in its own file
// and is listed in kCommands.
#include <array>
#include <span>
#include <string_view>

#include "cli/command_line.hpp"

int run_quality_command(std::span<const std::string_view> arguments);  // quality_command.cpp
int run_plan_command(std::span<const std::string_view> arguments);     // plan_command.cpp
int run_bench_command(std::span<const std::string_view> arguments);    // bench_command.cpp

namespace {

constexpr std::array<cli::Command, 3> kCommands{{
    {"quality", "epsilon, volume and closure of a contact set (JSON)", run_quality_command},
    {"plan", "run the on-line planner for a hand and an object (JSON)", run_plan_command},
    {"bench", "measure the planner on this machine (JSON with --json)", run_bench_command},
}};

}  // namespace

int main(int argc, char** argv) {
  return cli::run_program("grasp-tool", "Off-line tools for the interactive grasp planner.",
                          kCommands, argc, argv);
}
