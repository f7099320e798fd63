// The command line of every binary (handctl, grasp-tool, handsim,
// handsim-pucks): a CLI11 parser with our exit codes (0 ok, 1 failure, 2 bad
// command line), a usage line made from the options, errors that start with
// the command's name ("handctl run: --config is required"), and programs
// whose first argument picks a command.
#pragma once

#include <CLI/CLI.hpp>
#include <cstdio>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>

namespace cli {

inline constexpr int kExitOk = 0;
inline constexpr int kExitFailure = 1;
inline constexpr int kExitUsage = 2;

struct Streams {
  std::FILE* out = stdout;  // --help
  std::FILE* err = stderr;  // a bad command line
};

class HelpFormatter;

// One command's parser ("handctl run", "grasp-tool plan"). Add its options to
// app(), with type_name() set to what the usage line shows ("FILE.yaml");
// -h/--help is there already. A repeated option keeps its last value.
class CommandLine {
 public:
  CommandLine(std::string name, std::string description);

  CLI::App& app() noexcept { return app_; }

  // The arguments after the command's name. nullopt: parsed, go on. Else the
  // exit code: kExitOk after --help (the help printed on out), kExitUsage
  // after a bad command line (the error, the usage line and a pointer to
  // --help printed on err).
  std::optional<int> parse(std::span<const std::string_view> arguments, Streams streams = {});

  // A bad command line found after parsing (a rule the options cannot say):
  // prints "NAME: message" and the usage line on err, returns kExitUsage.
  int usage_error(std::string_view message, Streams streams = {}) const;

  std::string help() const { return app_.help(); }

 private:
  CLI::App app_;
  std::shared_ptr<HelpFormatter> formatter_;
};

// A program of commands (handctl, grasp-tool, handsim): its first argument
// names the command, which gets every argument after that name.
struct Command {
  std::string_view name;
  std::string_view summary;
  int (*run)(std::span<const std::string_view> arguments);
};

// `PROGRAM --help` (or `help`) lists the commands (exit 0); no command, an
// unknown one or an option before it is a bad command line (exit 2).
// Otherwise the command's exit code.
int run_program(std::string_view program, std::string_view description,
                std::span<const Command> commands, int argc, const char* const* argv);

}  // namespace cli
