// cli's validators on real options: what each accepts, what the value
// becomes, and the message (option name, what was expected, the bad text).
#include "cli/validators.hpp"

#include <gtest/gtest.h>

#include <cstdlib>
#include <string>
#include <vector>

#include "cli/command_line.hpp"

namespace {

// The error line of a parse that must fail, "" if it succeeded.
std::string parse_error(cli::CommandLine& command_line, std::vector<std::string_view> arguments) {
  char* buffer = nullptr;
  std::size_t size = 0;
  std::FILE* err = open_memstream(&buffer, &size);
  const std::optional<int> exit_code = command_line.parse(arguments, {stdout, err});
  std::fclose(err);
  std::string text(buffer, size);
  std::free(buffer);
  if (!exit_code) {
    return "";
  }
  EXPECT_EQ(*exit_code, cli::kExitUsage);
  return text.substr(0, text.find('\n'));
}

TEST(WholeNumber, ReadsDecimalEvenWithLeadingZeros) {
  cli::CommandLine command_line{"t", ""};
  std::uint64_t count = 0;
  command_line.app().add_option("--count", count)->transform(cli::whole_number());
  EXPECT_EQ(parse_error(command_line, {"--count", "010"}), "");
  EXPECT_EQ(count, 10u);
  EXPECT_EQ(parse_error(command_line, {"--count", "18446744073709551615"}), "");
  EXPECT_EQ(count, 18446744073709551615u);
}

TEST(WholeNumber, RejectsSignsHexFractionsAndBlanksNamingTheText) {
  for (const char* text :
       {"-1", "+1", "0x10", "1.5", "1e3", " 1", "1 ", "", "ten", "18446744073709551616"}) {
    cli::CommandLine command_line{"t", ""};
    std::uint64_t count = 0;
    command_line.app().add_option("--count", count)->transform(cli::whole_number());
    EXPECT_EQ(parse_error(command_line, {"--count", text}),
              "t: --count: must be a whole number >= 0, not '" + std::string(text) + "'");
  }
}

TEST(WholeNumber, RangeIsChecked) {
  cli::CommandLine command_line{"t", ""};
  std::size_t threads = 0;
  command_line.app().add_option("--threads", threads)->transform(cli::whole_number(1, 64));
  EXPECT_EQ(parse_error(command_line, {"--threads", "65"}),
            "t: --threads: must be a whole number in 1..64, not '65'");
  EXPECT_EQ(parse_error(command_line, {"--threads", "0"}),
            "t: --threads: must be a whole number in 1..64, not '0'");
  EXPECT_EQ(parse_error(command_line, {"--threads", "64"}), "");
  EXPECT_EQ(threads, 64u);
}

TEST(Number, AcceptsFiniteNumbersInRange) {
  cli::CommandLine command_line{"t", ""};
  double seconds = 0.0;
  command_line.app()
      .add_option("--duration-s", seconds)
      ->check(cli::number("a number of seconds >= 0", [](double value) { return value >= 0.0; }));
  EXPECT_EQ(parse_error(command_line, {"--duration-s", "2.5e-1"}), "");
  EXPECT_DOUBLE_EQ(seconds, 0.25);
  for (const char* text : {"soon", "inf", "nan", "-1", "1 s", " 1", ""}) {
    EXPECT_EQ(parse_error(command_line, {"--duration-s", text}),
              "t: --duration-s: must be a number of seconds >= 0, not '" + std::string(text) + "'");
  }
}

TEST(TextCheck, NamesWhatWasExpected) {
  cli::CommandLine command_line{"t", ""};
  std::string direction;
  command_line.app()
      .add_option("--approach-from", direction)
      ->check(cli::text_check("x,y,z", [](const std::string& text) { return text == "1,0,0"; }));
  EXPECT_EQ(parse_error(command_line, {"--approach-from", "up"}),
            "t: --approach-from: must be x,y,z, not 'up'");
  EXPECT_EQ(parse_error(command_line, {"--approach-from", "1,0,0"}), "");
  EXPECT_EQ(direction, "1,0,0");
}

enum class Method { fast, qhull, exact };

TEST(Choice, WordPicksTheValueAndTheAlternativesAreNamed) {
  cli::CommandLine command_line{"t", ""};
  Method method = Method::fast;
  cli::add_choice(command_line.app(), "--method", method,
                  {{"fast", Method::fast}, {"qhull", Method::qhull}, {"exact", Method::exact}},
                  "how");
  EXPECT_EQ(parse_error(command_line, {"--method", "qhull"}), "");
  EXPECT_EQ(method, Method::qhull);
  EXPECT_EQ(parse_error(command_line, {"--method", "slow"}),
            "t: --method: must be fast, qhull or exact, not 'slow'");
  EXPECT_TRUE(command_line.help().starts_with("usage: t [--method fast|qhull|exact]\n"))
      << command_line.help();
}

TEST(ParseNumber, WholeStringsOnly) {
  EXPECT_EQ(cli::parse_number("-0.5"), -0.5);
  EXPECT_EQ(cli::parse_number("0.5x"), std::nullopt);
  EXPECT_EQ(cli::parse_number("1e999"), std::nullopt);
  EXPECT_EQ(cli::parse_whole_number("65535"), 65535u);
  EXPECT_EQ(cli::parse_whole_number("-0"), std::nullopt);
}

}  // namespace
