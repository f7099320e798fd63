// The minimum-jerk scripted user in whole lockstep sessions (issue 16 §3):
// it reaches and holds, and after a slip it opens and reaches again.
#include <gtest/gtest.h>

#include "sim/session_runner.hpp"
#include "sim/task_completion.hpp"

namespace {

sim::SessionResult run(const sim::Scenario& scenario) {
  sim::SessionOptions options;
  options.scenario = scenario;
  return sim::run_lockstep_session(options);
}

TEST(HumanUserSession, ReachesTheGlassAndHoldsItWithoutARetry) {
  // handsim tasks' session 0 on the glass (seed 1 + 1000 x 5).
  const sim::SessionResult result =
      run(sim::task_scenario("glass", sim::task_seed(1, 5, 0), {sim::TaskInput::clean}));
  ASSERT_TRUE(result.time_to_hold_s.has_value());
  EXPECT_TRUE(result.grasp_held);
  EXPECT_LE(*result.time_to_hold_s, sim::kTaskLimit_s);
  // The hold comes after the reach and the close (both counted from arming;
  // time_to_hold_s from the reach's start, one cycle after arming).
  ASSERT_TRUE(result.time_to_close_s.has_value());
  EXPECT_GT(*result.time_to_hold_s, *result.time_to_close_s - 0.01);
  EXPECT_EQ(result.retries, 0U);
  EXPECT_EQ(result.slips, 0U);
  EXPECT_EQ(result.grasps_held, 1U);
}

// A drifting tracker (issue 16 §2's worst, 5 mm/s) and a user who aligns the
// hand the controller shows with the grasp it shows: the true hand is off by
// the drift when it closes, so the grasp fails the lift test. The display
// never shows the grasp reached, so the user closes at close_timeout_s (10 s)
// of pre-shape, 6 cm off by then (the drift runs from the tracker's first
// record, 6 s before arming); at 2 s, 4 cm off, that grasp held.
sim::Scenario drifting_cylinder() {
  sim::Scenario scenario = sim::task_scenario("cylinder", 3, {sim::TaskInput::clean});
  scenario.duration_s = 13.0;  // the slip at about 11.5 s, the new reach after it
  scenario.tracker.drift_m_per_s = 0.005;
  scenario.user.follows_display = true;
  return scenario;
}

TEST(HumanUserSession, AfterASlipTheUserOpensAndReachesAgainFromANewDirection) {
  const sim::SessionResult result = run(drifting_cylinder());
  ASSERT_GE(result.grasps_executed, 1U);
  EXPECT_GE(result.slips, 1U);
  EXPECT_GE(result.retries, 1U);
  EXPECT_GE(result.approaches_tried, 2U);
  EXPECT_FALSE(result.time_to_hold_s.has_value());
}

TEST(HumanUserSession, WithoutRetryOnSlipTheUserStopsAfterTheSlip) {
  sim::Scenario scenario = drifting_cylinder();
  scenario.user.human.retry_on_slip = false;
  const sim::SessionResult result = run(scenario);
  EXPECT_EQ(result.grasps_executed, 1U);
  EXPECT_FALSE(result.grasp_held);  // the same slip, judged after the run
  EXPECT_EQ(result.retries, 0U);
  EXPECT_EQ(result.approaches_tried, 1U);
}

}  // namespace
