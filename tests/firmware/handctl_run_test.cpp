// `handctl run` up to the point where it needs real devices: command line and
// configuration errors (exit 2, naming the option or key, or the --html file
// that cannot be written), and a clear error
// (exit 1) for a CAN interface that does not exist.
#include "firmware/handctl_run.hpp"

#include <gtest/gtest.h>

#include <array>
#include <string>
#include <string_view>

#include "doubles.hpp"

namespace {

using firmware_test::kShippedConfig;

int run(std::initializer_list<std::string_view> arguments) {
  return firmware::handctl_run({arguments.begin(), arguments.size()});
}

TEST(HandctlRun, MissingConfigOptionIsABadCommandLine) {
  testing::internal::CaptureStderr();
  EXPECT_EQ(run({}), 2);
  EXPECT_NE(testing::internal::GetCapturedStderr().find("--config is required"), std::string::npos);
}

TEST(HandctlRun, UnknownOptionIsNamed) {
  testing::internal::CaptureStderr();
  EXPECT_EQ(run({"--config", kShippedConfig, "--fast"}), 2);
  EXPECT_NE(testing::internal::GetCapturedStderr().find("unknown option '--fast'"),
            std::string::npos);
}

TEST(HandctlRun, OptionWithoutValueIsNamed) {
  testing::internal::CaptureStderr();
  EXPECT_EQ(run({"--config"}), 2);
  EXPECT_NE(testing::internal::GetCapturedStderr().find("--config: 1 required FILE.yaml missing"),
            std::string::npos);
}

TEST(HandctlRun, BadDurationIsNamed) {
  testing::internal::CaptureStderr();
  EXPECT_EQ(run({"--config", kShippedConfig, "--duration-s", "soon"}), 2);
  EXPECT_NE(testing::internal::GetCapturedStderr().find(
                "--duration-s: must be a number of seconds >= 0, not 'soon'"),
            std::string::npos);
}

TEST(HandctlRun, CountingAllocationsNeedsTheInterposedCounter) {
  testing::internal::CaptureStderr();
  EXPECT_EQ(run({"--config", kShippedConfig, "--count-allocations"}), 2);
  EXPECT_NE(testing::internal::GetCapturedStderr().find("no allocation counter"),
            std::string::npos);
}

// Before the planner is built or a device touched: a report that could
// not be written at the end is refused at the start.
TEST(HandctlRun, AnHtmlReportThatCannotBeWrittenIsRefusedFirst) {
  testing::internal::CaptureStderr();
  EXPECT_EQ(run({"--config", kShippedConfig, "--html", "/nonexistent/run.html"}), 2);
  const std::string error = testing::internal::GetCapturedStderr();
  EXPECT_NE(error.find("--html: /nonexistent/run.html: "), std::string::npos) << error;
  EXPECT_EQ(error.find("planner"), std::string::npos) << error;
}

TEST(HandctlRun, BadConfigurationNamesTheFileAndKey) {
  testing::internal::CaptureStderr();
  EXPECT_EQ(run({"--config", "/nonexistent/handctl.yaml"}), 2);
  EXPECT_NE(testing::internal::GetCapturedStderr().find("/nonexistent/handctl.yaml"),
            std::string::npos);
}

// The shipped configuration with a CAN interface no machine has.
std::string config_without_can() {
  const std::string config_path = testing::TempDir() + "/handctl_no_can.yaml";
  {
    std::string text;
    std::FILE* in = std::fopen(kShippedConfig.c_str(), "r");
    if (in == nullptr) {
      ADD_FAILURE() << "cannot read " << kShippedConfig;
      return config_path;
    }
    std::array<char, 4096> buffer{};
    std::size_t read = 0;
    while ((read = std::fread(buffer.data(), 1, buffer.size(), in)) > 0) {
      text.append(buffer.data(), read);
    }
    std::fclose(in);
    text.replace(text.find("interface: can0"), 15, "interface: nocan7");
    std::FILE* out = std::fopen(config_path.c_str(), "w");
    if (out == nullptr) {
      ADD_FAILURE() << "cannot write " << config_path;
      return config_path;
    }
    std::fwrite(text.data(), 1, text.size(), out);
    std::fclose(out);
  }
  return config_path;
}

TEST(HandctlRun, MissingCanInterfaceIsADeviceErrorNamingTheKey) {
  const std::string config_path = config_without_can();
  testing::internal::CaptureStderr();
  EXPECT_EQ(run({"--config", config_path, "--best-effort"}), 1);
  const std::string message = testing::internal::GetCapturedStderr();
  EXPECT_NE(message.find("CAN interface 'nocan7' (can.interface)"), std::string::npos) << message;
}

// --html creates its file first; a run that writes no page removes it
// again, and leaves a file that was there before alone.
TEST(HandctlRun, ARunThatWritesNoPageLeavesNoEmptyHtmlFile) {
  const std::string config_path = config_without_can();
  const std::string created = testing::TempDir() + "/handctl_no_page.html";
  std::remove(created.c_str());
  testing::internal::CaptureStderr();
  EXPECT_EQ(run({"--config", config_path, "--best-effort", "--html", created}), 1);
  (void)testing::internal::GetCapturedStderr();
  EXPECT_EQ(std::fopen(created.c_str(), "r"), nullptr) << created << " was left behind";

  const std::string existing = testing::TempDir() + "/handctl_old_page.html";
  std::FILE* old = std::fopen(existing.c_str(), "w");
  ASSERT_NE(old, nullptr);
  std::fputs("an older report", old);
  std::fclose(old);
  testing::internal::CaptureStderr();
  EXPECT_EQ(run({"--config", config_path, "--best-effort", "--html", existing}), 1);
  (void)testing::internal::GetCapturedStderr();
  std::FILE* kept = std::fopen(existing.c_str(), "r");
  ASSERT_NE(kept, nullptr) << existing << " was removed";
  std::array<char, 32> text{};
  EXPECT_EQ(std::fread(text.data(), 1, text.size(), kept), 15U);
  std::fclose(kept);
  std::remove(existing.c_str());
}

}  // namespace
