// `handsim tasks` (sim/handsim/tasks_command.hpp): its command line, its
// JSON, and the same figures for the same seed.
#include "tasks_command.hpp"

#include <gtest/gtest.h>

#include <cstdio>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace {

struct CommandRun {
  int exit_code = -1;
  std::string out;
  std::string err;
};

std::string read_all(std::FILE* file) {
  std::rewind(file);
  std::string text;
  char buffer[4096];
  for (std::size_t n; (n = std::fread(buffer, 1, sizeof buffer, file)) > 0;) {
    text.append(buffer, n);
  }
  std::fclose(file);
  return text;
}

CommandRun tasks(std::vector<std::string_view> arguments) {
  std::FILE* out = std::tmpfile();
  std::FILE* err = std::tmpfile();
  CommandRun run;
  run.exit_code = handsim::run_tasks_command(arguments, {out, err});
  run.out = read_all(out);
  run.err = read_all(err);
  return run;
}

TEST(TasksCommand, BadCommandLinesExitTwoNamingTheOption) {
  const std::vector<std::vector<std::string_view>> bad{
      {"--sessions", "0"},  {"--sessions", "ten"},    {"--objects", "mug,teapot"},
      {"--input", "foggy"}, {"--objects", "mug,mug"}, {"--seed", "-1"},
      {"--frobnicate"}};
  for (const auto& arguments : bad) {
    const CommandRun run = tasks(arguments);
    EXPECT_EQ(run.exit_code, 2) << arguments.front();
    EXPECT_NE(run.err.find("handsim tasks"), std::string::npos) << run.err;
    EXPECT_NE(run.err.find(std::string(arguments.front())), std::string::npos) << run.err;
    EXPECT_TRUE(run.out.empty());
  }
}

TEST(TasksCommand, HelpExitsZeroAndListsTheOptions) {
  const CommandRun run = tasks({"--help"});
  EXPECT_EQ(run.exit_code, 0);
  for (const char* option :
       {"--sessions", "--objects", "--input", "--seed", "--json", "--posture-channel"}) {
    EXPECT_NE(run.out.find(option), std::string::npos) << option;
  }
}

TEST(TasksCommand, JsonHasTheIssuesKeysOverallAndPerObject) {
  const CommandRun run = tasks({"--sessions", "1", "--objects", "glass", "--json", "--quiet"});
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const nlohmann::json json = nlohmann::json::parse(run.out);
  for (const nlohmann::json* figures : {&json, &json.at("objects").at("glass")}) {
    for (const char* key :
         {"median_time_to_hold_s", "p90_time_to_hold_s", "success_rate", "retries"}) {
      EXPECT_TRUE(figures->contains(key)) << key;
    }
    EXPECT_EQ(figures->at("sessions"), 1);
  }
  EXPECT_EQ(json.at("objects").size(), 1U);
  EXPECT_EQ(json.at("input"), "clean");
  ASSERT_EQ(json.at("sessions_run").size(), 1U);
  EXPECT_EQ(json.at("sessions_run")[0].at("object"), "glass");
  // One session: the median is its time to hold, or null when it failed.
  const nlohmann::json& time = json.at("sessions_run")[0].at("time_to_hold_s");
  const double rate = json.at("success_rate");
  EXPECT_EQ(json.at("median_time_to_hold_s").is_null(), rate == 0.0);
  if (rate > 0.0) {
    EXPECT_EQ(json.at("median_time_to_hold_s"), time);
  }
}

TEST(TasksCommand, TheSameSeedGivesTheSameJson) {
  const std::vector<std::string_view> arguments{"--sessions", "1",      "--objects", "bottle",
                                                "--seed",     "4",      "--input",   "noise",
                                                "--json",     "--quiet"};
  const CommandRun first = tasks(arguments);
  const CommandRun second = tasks(arguments);
  ASSERT_EQ(first.exit_code, 0) << first.err;
  EXPECT_EQ(first.out, second.out);
  EXPECT_FALSE(first.out.empty());
}

}  // namespace
