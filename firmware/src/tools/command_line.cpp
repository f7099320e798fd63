#include "tools/command_line.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdlib>

namespace tools {

bool ParsedArguments::has_flag(std::string_view name) const {
  return std::find(flags.begin(), flags.end(), name) != flags.end();
}

std::optional<std::string_view> ParsedArguments::value(std::string_view name) const {
  const auto it = values.find(name);
  if (it == values.end()) {
    return std::nullopt;
  }
  return std::string_view(it->second);
}

std::optional<ParsedArguments> parse_arguments(std::span<const std::string_view> arguments,
                                               std::span<const OptionSpec> specs,
                                               std::string& error) {
  ParsedArguments parsed;
  for (std::size_t i = 0; i < arguments.size(); ++i) {
    std::string_view argument = arguments[i];
    if (!argument.starts_with("--")) {
      parsed.positionals.emplace_back(argument);
      continue;
    }
    std::optional<std::string_view> inline_value;
    if (const auto equals = argument.find('='); equals != std::string_view::npos) {
      inline_value = argument.substr(equals + 1);
      argument = argument.substr(0, equals);
    }
    const auto spec = std::find_if(specs.begin(), specs.end(),
                                   [argument](const OptionSpec& s) { return s.name == argument; });
    if (spec == specs.end()) {
      error = "unknown option '" + std::string(argument) + "'";
      return std::nullopt;
    }
    if (!spec->takes_value) {
      if (inline_value) {
        error = "option '" + std::string(argument) + "' takes no value";
        return std::nullopt;
      }
      parsed.flags.emplace_back(argument);
      continue;
    }
    if (!inline_value) {
      if (i + 1 >= arguments.size()) {
        error = "option '" + std::string(argument) + "' needs a value";
        return std::nullopt;
      }
      inline_value = arguments[++i];
    }
    parsed.values[std::string(argument)] = std::string(*inline_value);
  }
  return parsed;
}

std::optional<std::uint64_t> parse_unsigned(std::string_view option, std::string_view text,
                                            std::string& error) {
  std::uint64_t value = 0;
  const auto [end, result] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (result != std::errc() || end != text.data() + text.size() || text.empty()) {
    error = "option '" + std::string(option) + "': '" + std::string(text) +
            "' is not a non-negative whole number";
    return std::nullopt;
  }
  return value;
}

std::optional<double> parse_double(std::string_view option, std::string_view text,
                                   std::string& error) {
  // strtod needs a terminated string; from_chars for double is not in every libstdc++.
  const std::string copy(text);
  char* end = nullptr;
  const double value = std::strtod(copy.c_str(), &end);
  if (copy.empty() || end != copy.c_str() + copy.size() || !std::isfinite(value)) {
    error = "option '" + std::string(option) + "': '" + copy + "' is not a finite number";
    return std::nullopt;
  }
  return value;
}

}  // namespace tools
