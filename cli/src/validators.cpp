#include "cli/validators.hpp"

#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdlib>

namespace cli {

std::optional<std::uint64_t> parse_whole_number(std::string_view text) {
  std::uint64_t value = 0;
  const char* const end = text.data() + text.size();
  const auto [stop, error] = std::from_chars(text.data(), end, value);
  if (text.empty() || error != std::errc() || stop != end) {
    return std::nullopt;
  }
  return value;
}

std::optional<double> parse_number(std::string_view text) {
  // strtod needs a terminated string and skips leading blanks, which a whole
  // argument must not have.
  const std::string copy(text);
  if (copy.empty() || std::isspace(static_cast<unsigned char>(copy.front())) != 0) {
    return std::nullopt;
  }
  char* end = nullptr;
  const double value = std::strtod(copy.c_str(), &end);
  if (end != copy.c_str() + copy.size() || !std::isfinite(value)) {
    return std::nullopt;
  }
  return value;
}

CLI::Validator text_check(std::string what, std::function<bool(const std::string&)> accepts) {
  return CLI::Validator(
      [what, accepts = std::move(accepts)](std::string& text) -> std::string {
        return accepts(text) ? std::string() : "must be " + what + ", not '" + text + "'";
      },
      "");
}

CLI::Validator number(std::string what, std::function<bool(double)> in_range) {
  return text_check(std::move(what), [in_range = std::move(in_range)](const std::string& text) {
    const std::optional<double> value = parse_number(text);
    return value && (!in_range || in_range(*value));
  });
}

CLI::Validator whole_number(std::uint64_t min, std::uint64_t max) {
  std::string what = "a whole number";
  if (max != std::numeric_limits<std::uint64_t>::max()) {
    what += " in " + std::to_string(min) + ".." + std::to_string(max);
  } else {
    what += " >= " + std::to_string(min);
  }
  return CLI::Validator(
      [what, min, max](std::string& text) -> std::string {
        const std::optional<std::uint64_t> value = parse_whole_number(text);
        if (!value || *value < min || *value > max) {
          return "must be " + what + ", not '" + text + "'";
        }
        text = std::to_string(*value);
        return {};
      },
      "");
}

CLI::Validator one_of(std::vector<std::string> words) {
  std::string what;
  for (std::size_t index = 0; index < words.size(); ++index) {
    if (index > 0) {
      what += index + 1 == words.size() ? " or " : ", ";
    }
    what += words[index];
  }
  return text_check(std::move(what), [words = std::move(words)](const std::string& text) {
    for (const std::string& word : words) {
      if (word == text) {
        return true;
      }
    }
    return false;
  });
}

}  // namespace cli
