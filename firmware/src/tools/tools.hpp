// The handctl bring-up tools, one function per subcommand. Each takes the
// arguments after its name and returns the process exit code (2: bad
// command line, naming the option).
#pragma once

#include <span>
#include <string_view>

namespace tools {

int tracker_echo(std::span<const std::string_view> arguments);
int can_probe(std::span<const std::string_view> arguments);
int hand_command(std::span<const std::string_view> arguments);
int latency(std::span<const std::string_view> arguments);

}  // namespace tools
