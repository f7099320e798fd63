// Command-line parsing shared by the handctl bring-up tools: --name VALUE
// options, --flag switches and positionals, with errors that name the option.
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace tools {

inline constexpr int kExitOk = 0;
inline constexpr int kExitFailure = 1;
inline constexpr int kExitUsage = 2;

struct OptionSpec {
  std::string_view name;  // with the leading dashes: "--port"
  bool takes_value = true;
};

struct ParsedArguments {
  std::map<std::string, std::string, std::less<>> values;
  std::vector<std::string> flags;
  std::vector<std::string> positionals;

  bool has_flag(std::string_view name) const;
  std::optional<std::string_view> value(std::string_view name) const;
};

// Returns nullopt and sets error ("unknown option '--x'", "option '--port'
// needs a value") on a bad command line. Accepts --name=value too.
std::optional<ParsedArguments> parse_arguments(std::span<const std::string_view> arguments,
                                               std::span<const OptionSpec> specs,
                                               std::string& error);

// Whole-string numbers only; error names the option and the text.
std::optional<std::uint64_t> parse_unsigned(std::string_view option, std::string_view text,
                                            std::string& error);
std::optional<double> parse_double(std::string_view option, std::string_view text,
                                   std::string& error);

}  // namespace tools
