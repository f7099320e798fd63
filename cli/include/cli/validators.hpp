// Checks for option values whose messages name the text they reject; CLI11
// puts the option's name in front: "--count: must be a whole number >= 0,
// not 'ten'". The number parsers behind them are here too, for values that
// are taken apart after parsing (handctl hand's DOF=rad,... list).
#pragma once

#include <CLI/CLI.hpp>
#include <cstdint>
#include <functional>
#include <limits>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace cli {

// Whole strings only: "12" but not "12 ", "0x10", "-1" or "1e3".
std::optional<std::uint64_t> parse_whole_number(std::string_view text);
// A finite decimal number ("0.5", "-1", "2e-3"); not "inf", "nan" or "1 s".
std::optional<double> parse_number(std::string_view text);

// "must be WHAT, not 'TEXT'" unless accepts(text).
CLI::Validator text_check(std::string what, std::function<bool(const std::string&)> accepts);

// A finite number for which in_range holds; what says which ("a number of
// seconds >= 0").
CLI::Validator number(std::string what, std::function<bool(double)> in_range = {});

// A decimal whole number in min..max, rewritten without leading zeros so
// CLI11's conversion (which reads "010" as octal) sees what was meant: add it
// with transform(), not check().
CLI::Validator whole_number(std::uint64_t min = 0,
                            std::uint64_t max = std::numeric_limits<std::uint64_t>::max());

// One of the given words: "must be fast or qhull, not 'slow'".
CLI::Validator one_of(std::vector<std::string> words);

// An option whose word picks a value: add_choice(app, "--method", method,
// {{"fast", Method::fast}, {"qhull", Method::qhull}}, "..."). Its usage is
// "--method fast|qhull".
template <typename T>
CLI::Option* add_choice(CLI::App& app, const std::string& name, T& value,
                        std::vector<std::pair<std::string, T>> choices,
                        const std::string& description) {
  std::vector<std::string> words;
  std::string type_name;
  for (const auto& choice : choices) {
    words.push_back(choice.first);
    type_name += (type_name.empty() ? "" : "|") + choice.first;
  }
  return app
      .add_option_function<std::string>(
          name,
          [&value, choices](const std::string& word) {
            for (const auto& choice : choices) {
              if (choice.first == word) {
                value = choice.second;
              }
            }
          },
          description)
      ->check(one_of(std::move(words)))
      ->type_name(type_name);
}

}  // namespace cli
