// Physics lift test with the Barrett: an enveloping cylinder grasp holds in
// all six gravity directions; one finger alone does not hold; a
// grasp starting in penetration fails before any simulation; the result is
// deterministic.
#include "planner/closing/lift_test.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <vector>

#include "closed_cylinder_grasp.hpp"
#include "closing_fixture.hpp"
#include "test_support/allocation_counter.hpp"

namespace {

using namespace closing_test;
using planner::closing::LiftTest;
using planner::closing::LiftTestConfig;
using planner::closing::LiftTestResult;
using planner::models::make_cylinder;
using planner::models::make_object;

constexpr double kOpen[4] = {0.0, 0.0, 0.0, 0.0};
constexpr double kRadius_m = kLiftCylinderRadius_m;

TEST(LiftTest, EnvelopingCylinderGraspHoldsInAllSixDirections) {
  const EnvelopingGrasp grasp;
  ASSERT_TRUE(grasp.rig.check->result().accepted);
  const LiftTestConfig config;
  const LiftTestResult result = grasp.lift(config);
  EXPECT_TRUE(result.held);
  EXPECT_EQ(result.directions_run, 6u);
  for (std::size_t d = 0; d < 6; ++d) {
    EXPECT_TRUE(result.held_per_direction[d]) << d;
  }
  EXPECT_LT(result.max_displacement_m, config.max_displacement_m);
  EXPECT_LT(result.max_rotation_rad, config.max_rotation_rad);
  EXPECT_LT(result.initial_penetration_m, config.max_initial_penetration_m);
  EXPECT_EQ(result.initial_contact_fingers, 3u);
  // The criteria are issue 15's: 10 mm, 15 degrees, 1 mm, after a squeeze.
  EXPECT_DOUBLE_EQ(config.max_displacement_m, 0.010);
  EXPECT_GT(config.settle_s, 0.0);
  EXPECT_NEAR(config.max_rotation_rad * 180.0 / std::numbers::pi, 15.0, 1e-12);
  EXPECT_DOUBLE_EQ(config.max_initial_penetration_m, 0.001);
}

// One fingertip alone, nothing opposing it, must not hold: a 20 mm thick
// disk sits between fingers 1 and 2 (25 mm either side of it) so only
// finger 3 reaches it, and 60 mm out from the palm (no approach to contact)
// so only its distal link does. (Nearer, finger 3 hooks the disk between
// its two links and, with rubber's friction of 1, holds it alone.)
TEST(LiftTest, OneFingerAloneDoesNotHold) {
  planner::closing::GraspCheckConfig check_config;
  // About 410 steps, most of them minimum steps next to the disk: the
  // default cap of 400 would stop this closing unfinished.
  check_config.closing.max_steps = 500;
  check_config.closing.approach_to_contact = false;
  ClosingRig rig(make_object("disk", make_cylinder(kRadius_m, 0.02)), check_config);
  rig.check->check(barrett_facing_minus_x(Vector3(kRadius_m + 0.060 + kBarrettPalmOffset_m, 0, 0)),
                   kOpen);
  const auto& closing = rig.check->closing();
  ASSERT_EQ(closing.status, planner::closing::ClosingStatus::converged);
  EXPECT_FALSE(rig.check->result().force_closure);
  LiftTestConfig config;
  config.stop_when_decided = false;  // every direction, to see which fail
  LiftTest test(rig.hand, rig.object, config);
  const LiftTestResult result =
      test.run(closing.X_ObjectHand, std::span(closing.dofs.data(), closing.dof_count),
               std::span(closing.breakaway_at.data(), closing.dof_count));
  EXPECT_FALSE(result.held);
  EXPECT_EQ(result.initial_contact_links, 1u);
  EXPECT_EQ(result.initial_contact_fingers, 1u);
  EXPECT_LT(result.initial_penetration_m, config.max_initial_penetration_m);
  std::size_t failed = 0;
  for (bool held : result.held_per_direction) {
    failed += held ? 0 : 1;
  }
  EXPECT_GE(failed, 3u);
}

TEST(LiftTest, InitialPenetrationFailsWithoutSimulating) {
  EnvelopingGrasp grasp;
  // 3 mm further along the approach (hand z = object -x): the palm is inside.
  grasp.X_ObjectHand.translation() += Vector3(-0.003, 0.0, 0.0);
  const LiftTestResult result = grasp.lift();
  EXPECT_FALSE(result.held);
  EXPECT_GT(result.initial_penetration_m, 0.001);
  EXPECT_EQ(result.simulated_s, 0.0);
}

TEST(LiftTest, SameGraspGivesTheSameResult) {
  const EnvelopingGrasp grasp;
  LiftTestConfig config;
  config.duration_per_direction_s = 0.2;  // enough steps for runs to diverge, if they could
  const LiftTestResult first = grasp.lift(config);
  const LiftTestResult second = grasp.lift(config);
  EXPECT_EQ(first.held, second.held);
  EXPECT_EQ(first.displacement_per_direction_m, second.displacement_per_direction_m);
  EXPECT_EQ(first.rotation_per_direction_rad, second.rotation_per_direction_rad);
  EXPECT_EQ(first.simulated_s, second.simulated_s);
}

// One LiftTest re-posed for grasp after grasp (the planner's hold check):
// the same verdicts as a fresh test for each and the same motions to a
// micron and a millidegree (the contact order differs, lift_test.hpp), and
// no heap allocation once it has run (DESIGN.md §5).
TEST(LiftTest, ReusedTestGivesFreshResultsWithoutAllocating) {
  const EnvelopingGrasp enveloping;
  const ClosedCylinderGrasp fingertips(0.15, 0.06, false);
  const LiftTestConfig config;
  const LiftTestResult fresh_enveloping = enveloping.lift(config);
  const LiftTestResult fresh_fingertips = fingertips.lift(config);
  LiftTest reused(enveloping.rig.hand, enveloping.rig.object, config);
  const auto run = [&](const ClosedCylinderGrasp& grasp) {
    return reused.run(grasp.X_ObjectHand, grasp.dofs, grasp.breakaway_at);
  };
  run(fingertips);  // warm-up
  run(enveloping);
  LiftTestResult again_enveloping;
  LiftTestResult again_fingertips;
  {
    test_support::AllocationScope scope;
    again_fingertips = run(fingertips);
    again_enveloping = run(enveloping);
    EXPECT_EQ(scope.allocations(), 0u);
  }
  for (const auto& [fresh, again] : {std::pair(fresh_enveloping, again_enveloping),
                                     std::pair(fresh_fingertips, again_fingertips)}) {
    EXPECT_EQ(fresh.held, again.held);
    EXPECT_EQ(fresh.directions_run, again.directions_run);
    for (std::size_t d = 0; d < 6; ++d) {
      EXPECT_NEAR(fresh.displacement_per_direction_m[d], again.displacement_per_direction_m[d],
                  1e-6)
          << d;
      EXPECT_NEAR(fresh.rotation_per_direction_rad[d], again.rotation_per_direction_rad[d], 2e-5)
          << d;
    }
    EXPECT_EQ(fresh.initial_contact_links, again.initial_contact_links);
  }
  EXPECT_TRUE(again_enveloping.held);
  EXPECT_GT(again_enveloping.simulated_s, 0.5);
}

}  // namespace
