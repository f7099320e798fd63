#include "cli/command_line.hpp"

#include <algorithm>
#include <array>
#include <vector>

#include "help_formatter.hpp"

namespace cli {
namespace {

// CLI11 collects what it could not place; the first of it, in our words.
std::string extras_message(const std::vector<std::string>& extras) {
  for (const std::string& extra : extras) {
    if (extra == "--") {
      continue;
    }
    if (extra.size() > 1 && extra.front() == '-') {
      return "unknown option '" + extra.substr(0, extra.find('=')) + "'";
    }
    return "unexpected argument '" + extra + "'";
  }
  return "unexpected arguments";
}

}  // namespace

CommandLine::CommandLine(std::string name, std::string description)
    : app_(std::move(description), std::move(name)), formatter_(std::make_shared<HelpFormatter>()) {
  app_.formatter(formatter_);
  app_.option_defaults()->group("options")->multi_option_policy(CLI::MultiOptionPolicy::TakeLast);
  app_.set_help_flag("-h,--help", "print this help and exit");
}

std::optional<int> CommandLine::parse(std::span<const std::string_view> arguments,
                                      Streams streams) {
  // CLI11 takes the arguments last first.
  std::vector<std::string> reversed(arguments.rbegin(), arguments.rend());
  try {
    app_.parse(std::move(reversed));
  } catch (const CLI::CallForHelp&) {
    std::fputs(app_.help().c_str(), streams.out);
    return kExitOk;
  } catch (const CLI::ExtrasError&) {
    return usage_error(extras_message(app_.remaining()), streams);
  } catch (const CLI::ParseError& error) {
    return usage_error(error.what(), streams);
  }
  return std::nullopt;
}

int CommandLine::usage_error(std::string_view message, Streams streams) const {
  const std::string& name = app_.get_name();
  const char* listed = app_.get_subcommands({}).empty() ? "option" : "command";
  std::fprintf(streams.err, "%s: %.*s\n%s%s --help lists every %s.\n", name.c_str(),
               static_cast<int>(message.size()), message.data(),
               formatter_->make_usage(&app_, name).c_str(), name.c_str(), listed);
  return kExitUsage;
}

int run_program(std::string_view program, std::string_view description,
                std::span<const Command> commands, int argc, const char* const* argv) {
  CommandLine command_line{std::string(program), std::string(description)};
  CLI::App& app = command_line.app();
  app.footer(std::string(program) + " <command> --help lists a command's options.");
  for (const Command& command : commands) {
    app.add_subcommand(std::string(command.name), std::string(command.summary))->group("commands");
  }
  const std::span<const char* const> raw(argv, static_cast<std::size_t>(argc));
  if (raw.size() < 2) {
    std::fputs(command_line.help().c_str(), stderr);
    return kExitUsage;
  }
  // Only the command's name is ours: what follows it is the command's own
  // command line, parsed by the command.
  const std::string_view name = raw[1] == std::string_view("help") ? "--help" : raw[1];
  const auto command = std::find_if(commands.begin(), commands.end(),
                                    [name](const Command& c) { return c.name == name; });
  if (command == commands.end()) {
    if (!name.starts_with("-")) {
      return command_line.usage_error("unknown command '" + std::string(name) + "'");
    }
    const std::array<std::string_view, 1> option{name};
    return command_line.parse(option).value_or(kExitUsage);
  }
  const std::vector<std::string_view> arguments(raw.begin() + 2, raw.end());
  return command->run(arguments);
}

}  // namespace cli
