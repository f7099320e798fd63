// The lift test's early stop changes the cost, not the verdict: a held and a
// dropped grasp get the same verdict per direction with stop_when_decided as
// from the full 1 s per direction, and the held one stops early because its
// object comes to rest.
#include <gtest/gtest.h>

#include <vector>

#include "closing_fixture.hpp"
#include "planner/closing/lift_test.hpp"

namespace {

using namespace closing_test;
using planner::closing::LiftTest;
using planner::closing::LiftTestConfig;
using planner::closing::LiftTestResult;
using planner::models::make_cylinder;
using planner::models::make_object;

constexpr double kOpen[4] = {0.0, 0.0, 0.0, 0.0};
constexpr double kRadius_m = 0.035;

struct ClosedGrasp {
  ClosedGrasp(double thickness_m, double palm_gap_m, bool approach_to_contact)
      : rig(make_object("cylinder", make_cylinder(kRadius_m, thickness_m)),
            check_config(approach_to_contact)) {
    rig.check->check(
        barrett_facing_minus_x(Vector3(kRadius_m + palm_gap_m + kBarrettPalmOffset_m, 0, 0)),
        kOpen);
    const auto& closing = rig.check->closing();
    X_ObjectHand = closing.X_ObjectHand;
    dofs.assign(closing.dofs.begin(), closing.dofs.begin() + closing.dof_count);
    breakaway_at.assign(closing.breakaway_at.begin(),
                        closing.breakaway_at.begin() + closing.dof_count);
  }
  static planner::closing::GraspCheckConfig check_config(bool approach_to_contact) {
    planner::closing::GraspCheckConfig config;
    config.closing.approach_to_contact = approach_to_contact;
    return config;
  }
  LiftTestResult lift(bool stop_when_decided) const {
    LiftTestConfig config;
    config.stop_when_decided = stop_when_decided;
    const LiftTest test(rig.hand, rig.object, config);
    return test.run(X_ObjectHand, dofs, breakaway_at);
  }

  ClosingRig rig;
  Pose X_ObjectHand = Pose::Identity();
  std::vector<double> dofs;
  std::vector<double> breakaway_at;
};

TEST(LiftTestEarlyStop, HeldGraspStopsEarlyWithTheFullRunsVerdict) {
  // The enveloping grasp of lift_test_test.
  const ClosedGrasp grasp(0.15, 0.025, true);
  const LiftTestResult full = grasp.lift(false);
  const LiftTestResult early = grasp.lift(true);
  ASSERT_TRUE(full.held);
  EXPECT_TRUE(early.held);
  EXPECT_EQ(early.held_per_direction, full.held_per_direction);
  EXPECT_NEAR(full.simulated_s, 6.0, 1e-9);
  // Every direction comes to rest well before its second is up.
  EXPECT_LT(early.simulated_s, 0.5 * full.simulated_s);
  for (std::size_t d = 0; d < 6; ++d) {
    EXPECT_LE(early.displacement_per_direction_m[d], full.displacement_per_direction_m[d]) << d;
  }
}

TEST(LiftTestEarlyStop, DroppedGraspFailsInTheFullRunsFirstFailingDirection) {
  // One fingertip on a disk (lift_test_test's OneFingerAloneDoesNotHold).
  const ClosedGrasp grasp(0.02, 0.060, false);
  const LiftTestResult full = grasp.lift(false);
  const LiftTestResult early = grasp.lift(true);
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
