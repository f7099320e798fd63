// cli::CommandLine and cli::run_program: --help on out with exit 0, a bad
// command line on err with exit 2 naming the option or argument, the usage
// line made from the options, and a command getting the arguments after its
// name.
#include "cli/command_line.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cstdlib>
#include <string>
#include <vector>

#include "test_support/captured_stream.hpp"

namespace {

using test_support::CapturedStream;

struct Parsed {
  std::optional<int> exit_code;
  std::string out;
  std::string err;
};

// "tool run --config FILE.yaml [--report FILE.json] [--quiet] [SCENARIO]".
struct RunCommand {
  cli::CommandLine command_line{"tool run", "Runs the thing."};
  std::string config;
  std::string report = "report.json";
  bool quiet = false;
  std::string scenario;

  RunCommand() {
    CLI::App& app = command_line.app();
    app.add_option("--config", config, "the configuration")->required()->type_name("FILE.yaml");
    app.add_option("--report", report, "where the report goes")->type_name("FILE.json");
    app.add_flag("--quiet", quiet, "no progress lines");
    app.add_option("SCENARIO", scenario, "a scenario file")->type_name("");
  }

  Parsed parse(std::vector<std::string_view> arguments) {
    CapturedStream out;
    CapturedStream err;
    Parsed parsed;
    parsed.exit_code = command_line.parse(arguments, {out.stream(), err.stream()});
    parsed.out = out.text();
    parsed.err = err.text();
    return parsed;
  }
};

TEST(CommandLine, ParsedOptionsReachTheirVariables) {
  RunCommand command;
  const Parsed parsed =
      command.parse({"--config", "a.yaml", "--quiet", "b.yaml", "--report=r.json"});
  EXPECT_FALSE(parsed.exit_code.has_value()) << parsed.err;
  EXPECT_EQ(command.config, "a.yaml");
  EXPECT_EQ(command.report, "r.json");
  EXPECT_TRUE(command.quiet);
  EXPECT_EQ(command.scenario, "b.yaml");
  EXPECT_TRUE(parsed.out.empty());
  EXPECT_TRUE(parsed.err.empty());
}

TEST(CommandLine, HelpGoesToOutAndExitsZero) {
  RunCommand command;
  const Parsed parsed = command.parse({"--help"});
  EXPECT_EQ(parsed.exit_code, cli::kExitOk);
  EXPECT_TRUE(parsed.out.starts_with(
      "usage: tool run --config FILE.yaml [--report FILE.json] [--quiet] [SCENARIO]\n"
      "Runs the thing.\n"))
      << parsed.out;
  EXPECT_NE(parsed.out.find("--report FILE.json"), std::string::npos) << parsed.out;
  EXPECT_NE(parsed.out.find("where the report goes"), std::string::npos) << parsed.out;
  EXPECT_TRUE(parsed.err.empty());
}

TEST(CommandLine, MissingRequiredOptionExitsTwoNamingIt) {
  RunCommand command;
  const Parsed parsed = command.parse({});
  EXPECT_EQ(parsed.exit_code, cli::kExitUsage);
  EXPECT_EQ(parsed.err,
            "tool run: --config is required\n"
            "usage: tool run --config FILE.yaml [--report FILE.json] [--quiet] [SCENARIO]\n"
            "tool run --help lists every option.\n");
  EXPECT_TRUE(parsed.out.empty());
}

TEST(CommandLine, UnknownOptionIsNamedWithoutItsValue) {
  RunCommand command;
  const Parsed parsed = command.parse({"--config", "a.yaml", "--fast=3"});
  EXPECT_EQ(parsed.exit_code, cli::kExitUsage);
  EXPECT_TRUE(parsed.err.starts_with("tool run: unknown option '--fast'\nusage:")) << parsed.err;
}

TEST(CommandLine, UnexpectedArgumentIsNamed) {
  RunCommand command;
  const Parsed parsed = command.parse({"--config", "a.yaml", "one.yaml", "two.yaml"});
  EXPECT_EQ(parsed.exit_code, cli::kExitUsage);
  EXPECT_TRUE(parsed.err.starts_with("tool run: unexpected argument 'two.yaml'\n")) << parsed.err;
}

TEST(CommandLine, OptionWithoutValueIsNamed) {
  RunCommand command;
  const Parsed parsed = command.parse({"--config"});
  EXPECT_EQ(parsed.exit_code, cli::kExitUsage);
  EXPECT_TRUE(parsed.err.starts_with("tool run: --config: 1 required FILE.yaml missing\n"))
      << parsed.err;
}

TEST(CommandLine, RepeatedOptionKeepsTheLastValue) {
  RunCommand command;
  const Parsed parsed = command.parse({"--config", "a.yaml", "--config", "b.yaml"});
  EXPECT_FALSE(parsed.exit_code.has_value()) << parsed.err;
  EXPECT_EQ(command.config, "b.yaml");
}

TEST(CommandLine, UsageErrorAfterParsingNamesTheCommand) {
  RunCommand command;
  CapturedStream err;
  EXPECT_EQ(command.command_line.usage_error("move takes one argument", {stdout, err.stream()}),
            cli::kExitUsage);
  EXPECT_TRUE(
      err.text().starts_with("tool run: move takes one argument\nusage: tool run --config"));
}

TEST(CommandLine, LongUsageLineWrapsUnderTheFirstItem) {
  cli::CommandLine command_line{"tool long", ""};
  std::array<std::string, 8> values;
  for (std::size_t index = 0; index < values.size(); ++index) {
    command_line.app()
        .add_option("--option-" + std::to_string(index), values[index])
        ->type_name("VALUE");
  }
  const std::string help = command_line.help();
  EXPECT_TRUE(
      help.starts_with("usage: tool long [--option-0 VALUE] [--option-1 VALUE] "
                       "[--option-2 VALUE]\n"
                       "                 [--option-3 VALUE]"))
      << help;
}

std::vector<std::string> g_run_arguments;

int record_run(std::span<const std::string_view> arguments) {
  g_run_arguments.assign(arguments.begin(), arguments.end());
  return 7;
}

constexpr std::array<cli::Command, 1> kCommands{{{"run", "runs the thing", record_run}}};

int run_program(std::initializer_list<const char*> arguments) {
  std::array<const char*, 8> argv{"tool"};
  std::copy(arguments.begin(), arguments.end(), argv.begin() + 1);
  return cli::run_program("tool", "Tools.", kCommands, static_cast<int>(arguments.size() + 1),
                          argv.data());
}

TEST(RunProgram, CommandGetsEveryArgumentAfterItsNameAndGivesTheExitCode) {
  g_run_arguments.clear();
  EXPECT_EQ(run_program({"run", "--config", "a", "--", "--help"}), 7);
  EXPECT_EQ(g_run_arguments, (std::vector<std::string>{"--config", "a", "--", "--help"}));
}

TEST(RunProgram, HelpListsTheCommandsAndExitsZero) {
  for (const char* help : {"--help", "-h", "help"}) {
    testing::internal::CaptureStdout();
    EXPECT_EQ(run_program({help}), cli::kExitOk);
    const std::string out = testing::internal::GetCapturedStdout();
    EXPECT_TRUE(out.starts_with("usage: tool <command> [options]\nTools.\n")) << out;
    EXPECT_NE(out.find("\ncommands:\n  run "), std::string::npos) << out;
    EXPECT_NE(out.find("runs the thing"), std::string::npos) << out;
  }
}

TEST(RunProgram, NoCommandPrintsTheHelpOnStderrAndExitsTwo) {
  testing::internal::CaptureStderr();
  EXPECT_EQ(run_program({}), cli::kExitUsage);
  EXPECT_TRUE(testing::internal::GetCapturedStderr().starts_with("usage: tool <command>"));
}

TEST(RunProgram, UnknownCommandOrOptionExitsTwoNamingIt) {
  testing::internal::CaptureStderr();
  EXPECT_EQ(run_program({"walk", "--fast"}), cli::kExitUsage);
  EXPECT_TRUE(testing::internal::GetCapturedStderr().starts_with(
      "tool: unknown command 'walk'\nusage: tool <command> [options]\n"
      "tool --help lists every command.\n"));
  testing::internal::CaptureStderr();
  EXPECT_EQ(run_program({"--fast", "run"}), cli::kExitUsage);
  EXPECT_TRUE(
      testing::internal::GetCapturedStderr().starts_with("tool: unknown option '--fast'\n"));
}

}  // namespace
