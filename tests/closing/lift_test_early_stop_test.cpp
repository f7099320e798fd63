// The lift test's early stop changes the cost, not the verdict: a held and a
// dropped grasp get the same verdict per direction with stop_when_decided as
// from the full run (the squeeze and 1 s of gravity per direction), and the
// held one stops early because its object comes to rest.
#include <gtest/gtest.h>

#include <vector>

#include "closed_cylinder_grasp.hpp"
#include "planner/closing/lift_test.hpp"

namespace {

using namespace closing_test;
using planner::closing::LiftTestConfig;
using planner::closing::LiftTestResult;

LiftTestResult lift(const ClosedCylinderGrasp& grasp, bool stop_when_decided) {
  LiftTestConfig config;
  config.stop_when_decided = stop_when_decided;
  return grasp.lift(config);
}

TEST(LiftTestEarlyStop, HeldGraspStopsEarlyWithTheFullRunsVerdict) {
  // The enveloping grasp of lift_test_test.
  const ClosedCylinderGrasp grasp(0.15, 0.025, true);
  ASSERT_EQ(grasp.rig.check->closing().status, planner::closing::ClosingStatus::converged);
  const LiftTestResult full = lift(grasp, false);
  const LiftTestResult early = lift(grasp, true);
  ASSERT_TRUE(full.held);
  EXPECT_TRUE(early.held);
  EXPECT_EQ(early.held_per_direction, full.held_per_direction);
  const LiftTestConfig defaults;
  EXPECT_NEAR(full.simulated_s, defaults.settle_s + 6.0 * defaults.duration_per_direction_s, 1e-9);
  // Every direction comes to rest well before its second is up.
  EXPECT_LT(early.simulated_s, 0.5 * full.simulated_s);
  for (std::size_t d = 0; d < 6; ++d) {
    EXPECT_LE(early.displacement_per_direction_m[d], full.displacement_per_direction_m[d]) << d;
  }
}

TEST(LiftTestEarlyStop, DroppedGraspFailsInTheFullRunsFirstFailingDirection) {
  // One fingertip on a disk (lift_test_test's OneFingerAloneDoesNotHold).
  const ClosedCylinderGrasp grasp(0.02, 0.060, false);
  ASSERT_EQ(grasp.rig.check->closing().status, planner::closing::ClosingStatus::converged);
  const LiftTestResult full = lift(grasp, false);
  const LiftTestResult early = lift(grasp, true);
  ASSERT_FALSE(full.held);
  EXPECT_FALSE(early.held);
  ASSERT_GE(early.directions_run, 1u);
  const std::size_t last = early.directions_run - 1;
  EXPECT_FALSE(early.held_per_direction[last]);
  for (std::size_t d = 0; d < 6; ++d) {
    EXPECT_EQ(early.held_per_direction[d], d < last ? full.held_per_direction[d] : false) << d;
  }
  EXPECT_FALSE(full.held_per_direction[last]);
}

}  // namespace
