// The scenario reader: every field read, and bad files rejected with the
// file, the line, the key and the problem.
#include "sim/scenario_loader.hpp"

#include <gtest/gtest.h>

namespace {

TEST(ScenarioLoader, ReadsEveryGroup) {
  const sim::Scenario scenario = sim::parse_scenario(R"(
name: flask-side
hand: barrett
object: flask
approaches_from: [[1, 0, 0], [0, 1, 0.5]]
seed: 7
duration_s: 20
user: {speed_m_per_s: 0.04, lift: false, cycles: 3}
planner: {slice_s: 0.1, stage1_steps_per_slice: 500, tests_per_slice: 2}
tracker: {position_noise_m: 0.001, silences_s: [[1.0, 2.5]]}
can: {puck_silent_at_s: 3, silent_puck: 2}
expect: {grasp_held: true, max_time_to_first_preshape_s: 4, lifecycle: fault,
         fault_reason: actuator_not_answering}
)",
                                                     "test.yaml");
  EXPECT_EQ(scenario.name, "flask-side");
  EXPECT_EQ(scenario.object, "flask");
  ASSERT_EQ(scenario.approaches_from.size(), 2U);
  EXPECT_DOUBLE_EQ(scenario.approaches_from[1][2], 0.5);
  EXPECT_EQ(scenario.seed, 7U);
  EXPECT_DOUBLE_EQ(scenario.user.speed_m_per_s, 0.04);
  EXPECT_FALSE(scenario.user.lift);
  EXPECT_EQ(scenario.user.cycles, 3U);
  EXPECT_EQ(scenario.planner.stage1_steps_per_slice, 500U);
  ASSERT_EQ(scenario.tracker.silences_s.size(), 1U);
  EXPECT_DOUBLE_EQ(scenario.tracker.silences_s[0][1], 2.5);
  EXPECT_EQ(scenario.can.silent_puck, 2U);
  ASSERT_TRUE(scenario.can.puck_silent_at_s.has_value());
  EXPECT_EQ(*scenario.expect.fault_reason, "actuator_not_answering");
  EXPECT_TRUE(*scenario.expect.grasp_held);
}

TEST(ScenarioLoader, ReadsTheImperfectWristInputKeys) {
  const sim::Scenario scenario = sim::parse_scenario(R"(
user: {arm_lag: {natural_frequency_hz: 1.5, damping_ratio: 0.4}, follows_display: true}
tracker: {drift_m_per_s: 0.005, dropout_rate_hz: 2, max_dropout_s: 0.15}
expect: {max_target_changes_per_s: 3}
)",
                                                     "test.yaml");
  EXPECT_DOUBLE_EQ(scenario.user.arm_lag.natural_frequency_hz, 1.5);
  EXPECT_DOUBLE_EQ(scenario.user.arm_lag.damping_ratio, 0.4);
  EXPECT_TRUE(scenario.user.follows_display);
  EXPECT_DOUBLE_EQ(scenario.tracker.drift_m_per_s, 0.005);
  EXPECT_DOUBLE_EQ(scenario.tracker.dropout_rate_hz, 2.0);
  EXPECT_DOUBLE_EQ(scenario.tracker.max_dropout_s, 0.15);
  EXPECT_EQ(*scenario.expect.max_target_changes_per_s, 3U);
  // Off unless given.
  const sim::Scenario plain = sim::parse_scenario("name: plain\n", "plain.yaml");
  EXPECT_DOUBLE_EQ(plain.user.arm_lag.natural_frequency_hz, 0.0);
  EXPECT_FALSE(plain.user.follows_display);
  EXPECT_DOUBLE_EQ(plain.tracker.drift_m_per_s, 0.0);
  EXPECT_DOUBLE_EQ(plain.tracker.dropout_rate_hz, 0.0);
  EXPECT_FALSE(plain.expect.max_target_changes_per_s.has_value());
  // A lag needs its frequency, in range.
  try {
    sim::parse_scenario("user: {arm_lag: {damping_ratio: 0.4}}\n", "bad.yaml");
    FAIL() << "no error";
  } catch (const sim::ScenarioError& error) {
    EXPECT_EQ(error.key(), "user.arm_lag.natural_frequency_hz");
  }
  try {
    sim::parse_scenario("tracker: {drift_m_per_s: 1}\n", "bad.yaml");
    FAIL() << "no error";
  } catch (const sim::ScenarioError& error) {
    EXPECT_EQ(error.key(), "tracker.drift_m_per_s");
  }
}

TEST(ScenarioLoader, ReadsThePostureChannelScript) {
  const sim::Scenario constant = sim::parse_scenario(
      "posture_channel: {values: [0.2, 0.9], noise: 0.05, rate_hz: 50, nan_s: [[1, 2]], "
      "silences_s: [[3, 4]], out_of_range_s: [[5, 6]]}\n",
      "test.yaml");
  ASSERT_TRUE(constant.posture_channel.has_value());
  const sim::PostureChannelScript& script = *constant.posture_channel;
  EXPECT_EQ(script.channel_count, 2u);
  ASSERT_EQ(script.schedule.size(), 1u);
  EXPECT_DOUBLE_EQ(script.schedule[0][1], 0.2);
  EXPECT_DOUBLE_EQ(script.schedule[0][2], 0.9);
  EXPECT_DOUBLE_EQ(script.noise, 0.05);
  EXPECT_DOUBLE_EQ(script.rate_hz, 50.0);
  EXPECT_EQ(script.nan_s.size(), 1u);
  EXPECT_EQ(script.silences_s.size(), 1u);
  EXPECT_EQ(script.out_of_range_s.size(), 1u);
  const sim::Scenario stepped =
      sim::parse_scenario("posture_channel: {schedule: [[0, 0.1], [2.5, 0.8]]}\n", "test.yaml");
  ASSERT_EQ(stepped.posture_channel->schedule.size(), 2u);
  EXPECT_EQ(stepped.posture_channel->channel_count, 1u);
  EXPECT_DOUBLE_EQ(stepped.posture_channel->schedule[1][0], 2.5);
  EXPECT_FALSE(sim::parse_scenario("name: plain\n", "plain.yaml").posture_channel.has_value());
  const auto key_of = [](const char* text) {
    try {
      sim::parse_scenario(text, "bad.yaml");
    } catch (const sim::ScenarioError& error) {
      return error.key();
    }
    return std::string("(no error)");
  };
  EXPECT_EQ(key_of("posture_channel: {values: [0.1], schedule: [[0, 0.1]]}\n"),
            "posture_channel.schedule");
  EXPECT_EQ(key_of("posture_channel: {noise: 0.1}\n"), "posture_channel");
  EXPECT_EQ(key_of("posture_channel: {values: [0.1, 0.2, 0.3]}\n"), "posture_channel.values");
  EXPECT_EQ(key_of("posture_channel: {schedule: [[2, 0.1], [1, 0.2]]}\n"),
            "posture_channel.schedule[1]");
  EXPECT_EQ(key_of("posture_channel: {schedule: [[0, 0.1], [1, 0.2, 0.3]]}\n"),
            "posture_channel.schedule[1]");
}

TEST(ScenarioLoader, UnknownKeyNamesTheFileAndTheKey) {
  try {
    sim::parse_scenario("user: {sped_m_per_s: 0.05}\n", "bad.yaml");
    FAIL() << "no error";
  } catch (const sim::ScenarioError& error) {
    EXPECT_EQ(error.source(), "bad.yaml");
    EXPECT_EQ(error.line(), 1);
    EXPECT_EQ(error.key(), "user.sped_m_per_s");
    EXPECT_NE(error.problem().find("unknown key"), std::string::npos);
  }
}

TEST(ScenarioLoader, OutOfRangeNumberNamesTheRange) {
  try {
    sim::parse_scenario("user: {speed_m_per_s: -1}\n", "bad.yaml");
    FAIL() << "no error";
  } catch (const sim::ScenarioError& error) {
    EXPECT_EQ(error.key(), "user.speed_m_per_s");
    EXPECT_NE(error.problem().find("[0.001, 1]"), std::string::npos) << error.problem();
  }
}

TEST(ScenarioLoader, ZeroApproachDirectionIsRejected) {
  EXPECT_THROW(sim::parse_scenario("approaches_from: [[0, 0, 0]]\n", "bad.yaml"),
               sim::ScenarioError);
}

TEST(ScenarioLoader, MissingFileIsAnError) {
  try {
    sim::load_scenario_file("/nonexistent/scenario.yaml");
    FAIL() << "no error";
  } catch (const sim::ScenarioError& error) {
    EXPECT_EQ(error.source(), "/nonexistent/scenario.yaml");
    EXPECT_STREQ(error.what(), "/nonexistent/scenario.yaml: cannot open the file");
  }
}

TEST(ScenarioLoader, InvalidYamlGivesTheLine) {
  try {
    sim::parse_scenario("name: a\nuser: {speed_m_per_s: [\n", "bad.yaml");
    FAIL() << "no error";
  } catch (const sim::ScenarioError& error) {
    EXPECT_GT(error.line(), 1);
    EXPECT_NE(error.problem().find("not valid YAML"), std::string::npos) << error.problem();
  }
}

TEST(ScenarioLoader, TheMessageNamesFileLineAndKey) {
  try {
    sim::parse_scenario("name: a\nuser:\n  speed_m_per_s: -1\n", "bad.yaml");
    FAIL() << "no error";
  } catch (const sim::ScenarioError& error) {
    EXPECT_STREQ(error.what(),
                 "bad.yaml:3: key 'user.speed_m_per_s': must be in [0.001, 1], got -1");
  }
}

TEST(ScenarioLoader, ABadListItemIsNamedByItsIndex) {
  try {
    sim::parse_scenario("tracker:\n  silences_s: [[1, 2], [3, 2]]\n", "bad.yaml");
    FAIL() << "no error";
  } catch (const sim::ScenarioError& error) {
    EXPECT_EQ(error.key(), "tracker.silences_s[1]");
    EXPECT_EQ(error.line(), 2);
    EXPECT_EQ(error.problem(), "end must be after start");
  }
}

TEST(ScenarioLoader, CountsMustBeIntegers) {
  try {
    sim::parse_scenario("user: {cycles: 2.5}\n", "bad.yaml");
    FAIL() << "no error";
  } catch (const sim::ScenarioError& error) {
    EXPECT_EQ(error.key(), "user.cycles");
    EXPECT_EQ(error.problem(), "must be an integer, got '2.5'");
  }
}

}  // namespace
