// Solution choice: the reference's distance, tie-break, hysteresis, drop.
#include "firmware/solution_selection.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>

#include "doubles.hpp"

namespace {

using firmware_test::hand_at;
using firmware_test::solution_at;

planner::online::SolutionSnapshot snapshot_of(
    std::initializer_list<planner::online::GraspSolution> solutions) {
  planner::online::SolutionSnapshot snapshot;
  for (const auto& solution : solutions) {
    snapshot.solutions[snapshot.solution_count++] = solution;
  }
  return snapshot;
}

TEST(ApproachDistance, IgnoresMotionAlongTheApproachAxis) {
  const firmware::SelectionParams params;
  const auto distance = firmware::approach_distance(hand_at(0, 0, -0.15), hand_at(0, 0, 0), params);
  EXPECT_NEAR(distance.value, 0.0, 1e-12);
  EXPECT_TRUE(distance.ahead);
  EXPECT_NEAR(distance.translation_m, 0.15, 1e-12);
}

TEST(ApproachDistance, ScalesLateralOffsetBy50mmAndAngleByQuarterPi) {
  const firmware::SelectionParams params;
  EXPECT_NEAR(firmware::approach_distance(hand_at(0, 0, 0), hand_at(0.025, 0, 0), params).value,
              0.5, 1e-12);
  planner::Pose turned = planner::Pose::Identity();
  turned.rotate(Eigen::AngleAxisd(std::numbers::pi / 8.0, planner::Vector3::UnitX()));
  const auto distance = firmware::approach_distance(hand_at(0, 0, 0), turned, params);
  EXPECT_NEAR(distance.value, 0.5, 1e-12);
  EXPECT_NEAR(distance.angle_rad, std::numbers::pi / 8.0, 1e-12);
}

TEST(ApproachDistance, TellsWhetherTheSolutionIsBehind) {
  const firmware::SelectionParams params;
  EXPECT_FALSE(firmware::approach_distance(hand_at(0, 0, 0.1), hand_at(0, 0, 0), params).ahead);
}

TEST(SolutionSelector, PicksTheNearestByTheApproachDistance) {
  firmware::SolutionSelector selector({}, 4);
  const auto snapshot =
      snapshot_of({solution_at(1, 0.030, 0, 0, 0.1, {}), solution_at(2, 0.010, 0, 0, 0.1, {}),
                   solution_at(3, 0.020, 0, 0, 0.9, {})});
  const auto selection = selector.select(snapshot, hand_at(0, 0, -0.1));
  ASSERT_TRUE(selection.has_value());
  EXPECT_EQ(selection->solution_id, 2U);
}

TEST(SolutionSelector, BreaksTiesByQuality) {
  firmware::SolutionSelector selector({}, 4);
  const auto snapshot =
      snapshot_of({solution_at(1, 0.010, 0, 0, 0.1, {}), solution_at(2, 0, 0.0105, 0, 0.3, {})});
  const auto selection = selector.select(snapshot, hand_at(0, 0, -0.1));
  ASSERT_TRUE(selection.has_value());
  EXPECT_EQ(selection->solution_id, 2U);  // within the tie tolerance, higher epsilon
}

TEST(SolutionSelector, HysteresisKeepsTheChoiceUntilAnotherIsClearlyNearer) {
  firmware::SolutionSelector selector({}, 4);  // hysteresis 0.1 = 5 mm sideways
  const auto first = snapshot_of({solution_at(1, 0.020, 0, 0, 0.1, {})});
  ASSERT_EQ(selector.select(first, hand_at(0, 0, -0.1))->solution_id, 1U);

  const auto slightly_nearer =
      snapshot_of({solution_at(1, 0.020, 0, 0, 0.1, {}), solution_at(2, 0.017, 0, 0, 0.1, {})});
  EXPECT_EQ(selector.select(slightly_nearer, hand_at(0, 0, -0.1))->solution_id, 1U);

  const auto clearly_nearer =
      snapshot_of({solution_at(1, 0.020, 0, 0, 0.1, {}), solution_at(2, 0.010, 0, 0, 0.1, {})});
  EXPECT_EQ(selector.select(clearly_nearer, hand_at(0, 0, -0.1))->solution_id, 2U);
}

TEST(SolutionSelector, DropsSolutionsBeyondTheCutOff) {
  firmware::SolutionSelector selector({}, 4);
  const auto snapshot = snapshot_of({solution_at(1, 0.060, 0, 0, 0.9, {})});  // 1.2 > 1.0
  EXPECT_FALSE(selector.select(snapshot, hand_at(0, 0, -0.1)).has_value());
}

TEST(SolutionSelector, IgnoresUnusableSolutions) {
  firmware::SolutionSelector selector({}, 4);
  auto wrong_dofs = solution_at(1, 0, 0, 0, 0.9, {});
  wrong_dofs.dof_count = 3;
  auto not_finite = solution_at(2, 0, 0, 0, 0.9, {});
  not_finite.pregrasp_dofs_rad[1] = std::numeric_limits<double>::quiet_NaN();
  auto bad_pose = solution_at(3, 0, 0, 0, 0.9, {});
  bad_pose.X_ObjectHand[3] = std::numeric_limits<double>::infinity();
  auto too_many = snapshot_of({wrong_dofs, not_finite, bad_pose});
  EXPECT_FALSE(selector.select(too_many, hand_at(0, 0, -0.1)).has_value());
  too_many.solution_count = 1000;  // a corrupt count is bounded by the capacity
  EXPECT_FALSE(selector.select(too_many, hand_at(0, 0, -0.1)).has_value());
}

}  // namespace

namespace {

TEST(SolutionSelector, IgnoresPosturesOutsideTheJointRangesAndPosesThatAreNotRotations) {
  firmware::SelectionParams params;
  for (std::size_t dof = 0; dof < 4; ++dof) {
    params.min_rad[dof] = 0.0;
    params.max_rad[dof] = 2.0;
  }
  auto inside = solution_at(1, 0, 0, 0, 0.9, {});
  inside.pregrasp_dofs_rad = {0.0, 1.0, 2.0, 2.0 + 1e-7};  // rounding is allowed
  inside.closed_dofs_rad = inside.pregrasp_dofs_rad;
  EXPECT_TRUE(firmware::solution_is_usable(inside, 4, params));

  auto past_limit = inside;
  past_limit.pregrasp_dofs_rad[2] = 2.01;
  EXPECT_FALSE(firmware::solution_is_usable(past_limit, 4, params));
  auto closed_below = inside;
  closed_below.closed_dofs_rad[0] = -0.01;
  EXPECT_FALSE(firmware::solution_is_usable(closed_below, 4, params));
  auto huge = inside;
  huge.pregrasp_dofs_rad[1] = 1e300;
  EXPECT_FALSE(firmware::solution_is_usable(huge, 4, params));
  auto scaled = inside;
  scaled.X_ObjectHand[0] = 2.0;  // not a rotation
  EXPECT_FALSE(firmware::solution_is_usable(scaled, 4, params));
  auto mirrored = inside;
  mirrored.X_ObjectHand[0] = -1.0;  // orthonormal, determinant -1
  EXPECT_FALSE(firmware::solution_is_usable(mirrored, 4, params));

  firmware::SolutionSelector selector(params, 4);
  auto snapshot = snapshot_of({past_limit, huge, inside});
  snapshot.sequence = 1;
  const auto chosen = selector.select(snapshot, hand_at(0, 0, -0.1));
  ASSERT_TRUE(chosen.has_value());
  EXPECT_EQ(chosen->solution_id, 1U);
  EXPECT_EQ(selector.rejected_solutions(), 2U);
  (void)selector.select(snapshot, hand_at(0, 0, -0.1));  // the same snapshot again
  EXPECT_EQ(selector.rejected_solutions(), 2U);
  snapshot.sequence = 2;
  (void)selector.select(snapshot, hand_at(0, 0, -0.1));
  EXPECT_EQ(selector.rejected_solutions(), 4U);
}

}  // namespace
