// The task-completion figures (sim/task_completion.hpp): Wilson interval,
// quantiles with failed sessions, totals.
#include <gtest/gtest.h>

#include <algorithm>
#include <vector>

#include "sim/task_completion.hpp"

namespace {

sim::TaskOutcome outcome(std::optional<double> time_to_hold_s, std::uint32_t retries = 0) {
  sim::TaskOutcome made;
  made.object = "mug";
  made.time_to_hold_s = time_to_hold_s;
  made.retries = retries;
  return made;
}

TEST(TaskFigures, WilsonIntervalMatchesItsFormula) {
  // 10 of 10: [10 / (10 + z^2), 1]; 5 of 10: symmetric about 0.5.
  const sim::WilsonInterval all = sim::wilson_interval(10, 10);
  EXPECT_NEAR(all.low, 10.0 / (10.0 + 1.96 * 1.96), 1e-12);
  EXPECT_DOUBLE_EQ(all.high, 1.0);
  const sim::WilsonInterval half = sim::wilson_interval(5, 10);
  EXPECT_NEAR(half.low, 0.2366, 1e-4);
  EXPECT_NEAR(half.low + half.high, 1.0, 1e-12);
  const sim::WilsonInterval none = sim::wilson_interval(0, 10);
  EXPECT_DOUBLE_EQ(none.low, 0.0);
  EXPECT_NEAR(none.high, 1.0 - all.low, 1e-12);
}

TEST(TaskFigures, AFailedSessionCountsAsLongerThanAnyHeldOne) {
  const std::vector<sim::TaskOutcome> outcomes{outcome(2.0), outcome(std::nullopt), outcome(1.0),
                                               outcome(35.0), outcome(3.0)};
  // Sorted: 1, 2, 3, then the two failures (35 s is past the 30 s limit).
  EXPECT_EQ(sim::time_to_hold_quantile(outcomes, 0.5), 3.0);
  EXPECT_EQ(sim::time_to_hold_quantile(outcomes, 0.6), 3.0);
  EXPECT_EQ(sim::time_to_hold_quantile(outcomes, 0.9), std::nullopt);
  EXPECT_EQ(sim::time_to_hold_quantile(outcomes, 0.2), 1.0);
}

TEST(TaskFigures, CountsSuccessesWithinTheLimitAndSumsRetries) {
  const std::vector<sim::TaskOutcome> outcomes{outcome(2.0, 0), outcome(29.0, 3), outcome(31.0, 4),
                                               outcome(std::nullopt, 5)};
  const sim::TaskFigures figures = sim::task_figures(outcomes);
  EXPECT_EQ(figures.sessions, 4U);
  EXPECT_EQ(figures.successes, 2U);
  EXPECT_DOUBLE_EQ(figures.success_rate, 0.5);
  EXPECT_EQ(figures.retries, 12U);
  EXPECT_DOUBLE_EQ(figures.mean_retries, 3.0);
  EXPECT_EQ(figures.median_time_to_hold_s, 29.0);
  EXPECT_EQ(figures.p90_time_to_hold_s, std::nullopt);
}

TEST(TaskFigures, SessionSeedsDifferPerObjectAndSession) {
  EXPECT_NE(sim::task_seed(1, 0, 1), sim::task_seed(1, 1, 0));
  EXPECT_NE(sim::task_seed(1, 0, 0), sim::task_seed(2, 0, 0));
  EXPECT_EQ(sim::task_seed(1, 2, 3), sim::task_seed(1, 2, 3));
}

TEST(TaskScenario, InputPresetsSetTheScenarioKeysOfIssue16) {
  const sim::Scenario noise = sim::task_scenario("mug", 5, {sim::TaskInput::noise});
  EXPECT_DOUBLE_EQ(noise.tracker.position_noise_m, 0.010);
  EXPECT_NEAR(noise.tracker.angle_noise_rad, 0.0524, 1e-4);
  const sim::Scenario dropouts = sim::task_scenario("mug", 5, {sim::TaskInput::dropouts});
  EXPECT_DOUBLE_EQ(dropouts.tracker.dropout_rate_hz, 2.0);
  EXPECT_DOUBLE_EQ(dropouts.tracker.max_dropout_s, 0.2);
  const sim::Scenario lag = sim::task_scenario("mug", 5, {sim::TaskInput::lag});
  EXPECT_DOUBLE_EQ(lag.user.arm_lag.natural_frequency_hz, 1.5);
  EXPECT_DOUBLE_EQ(lag.user.arm_lag.damping_ratio, 0.4);
  const sim::Scenario clean = sim::task_scenario("mug", 5, {sim::TaskInput::clean});
  EXPECT_EQ(clean.tracker.position_noise_m, 0.0);
  EXPECT_EQ(clean.tracker.dropout_rate_hz, 0.0);
  EXPECT_EQ(clean.user.arm_lag.natural_frequency_hz, 0.0);
  EXPECT_EQ(clean.user.reach, sim::ReachStyle::minimum_jerk);
  EXPECT_EQ(clean.hand, "barrett");
  EXPECT_EQ(clean.seed, 5U);
  EXPECT_FALSE(clean.posture_channel.has_value());
}

TEST(TaskScenario, ThePostureChannelAsksForADrawnPosturePerSession) {
  double lowest = 1.0;
  double highest = 0.0;
  for (std::uint64_t seed = 1; seed <= 40; ++seed) {
    const sim::Scenario scenario = sim::task_scenario("mug", seed, {sim::TaskInput::clean, true});
    ASSERT_TRUE(scenario.posture_channel.has_value());
    const sim::PostureChannelScript& channel = *scenario.posture_channel;
    EXPECT_EQ(channel.channel_count, 1u);
    EXPECT_DOUBLE_EQ(channel.noise, 0.05);
    ASSERT_EQ(channel.schedule.size(), 1u);
    lowest = std::min(lowest, channel.schedule[0][1]);
    highest = std::max(highest, channel.schedule[0][1]);
  }
  EXPECT_LT(lowest, 0.2) << "the wishes spread over the channel's range";
  EXPECT_GT(highest, 0.8);
}

}  // namespace
