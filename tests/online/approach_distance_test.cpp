// distance_outside_approach: the reference's measure of how far a solution is
// from the user's hand, ignoring motion along the approach axis.
#include "planner/online/approach_distance.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace {

using planner::Pose;
using planner::Vector3;
using planner::online::distance_outside_approach;

const Vector3 kApproach_Hand = Vector3::UnitZ();

Pose hand_at(const Vector3& p_ObjectHand) {
  Pose X_ObjectHand = Pose::Identity();
  X_ObjectHand.translation() = p_ObjectHand;
  return X_ObjectHand;
}

TEST(ApproachDistance, IgnoresMotionAlongTheApproachAxis) {
  const auto distance = distance_outside_approach(hand_at({0.0, 0.0, 0.0}),
                                                  hand_at({0.0, 0.0, 0.12}), kApproach_Hand);
  EXPECT_NEAR(distance.value, 0.0, 1e-12);
  EXPECT_TRUE(distance.ahead);
}

TEST(ApproachDistance, FiftyMillimetresSidewaysIsOne) {
  const auto distance = distance_outside_approach(hand_at({0.0, 0.0, 0.0}),
                                                  hand_at({0.03, 0.04, 0.2}), kApproach_Hand);
  EXPECT_NEAR(distance.value, 1.0, 1e-12);
}

TEST(ApproachDistance, FortyFiveDegreesIsOne) {
  Pose X_ObjectSolution = hand_at({0.0, 0.0, 0.05});
  X_ObjectSolution.linear() = Eigen::AngleAxisd(M_PI / 4, Vector3::UnitX()).toRotationMatrix();
  const auto distance =
      distance_outside_approach(hand_at({0.0, 0.0, 0.0}), X_ObjectSolution, kApproach_Hand);
  EXPECT_NEAR(distance.value, 1.0, 1e-12);
}

TEST(ApproachDistance, LargerOfAngleAndLateralWins) {
  Pose X_ObjectSolution = hand_at({0.01, 0.0, 0.0});  // 0.2 lateral
  X_ObjectSolution.linear() = Eigen::AngleAxisd(M_PI / 8, Vector3::UnitY()).toRotationMatrix();
  const auto distance =
      distance_outside_approach(hand_at({0.0, 0.0, 0.0}), X_ObjectSolution, kApproach_Hand);
  EXPECT_NEAR(distance.value, 0.5, 1e-12);
}

TEST(ApproachDistance, UsesTheCurrentHandFrameNotTheObjectFrame) {
  // The hand looks along object -x; a solution 5 cm further along object -x
  // is straight ahead, while one 5 cm along object +z is sideways.
  Pose X_ObjectNow = hand_at({0.2, 0.0, 0.0});
  X_ObjectNow.linear() = Eigen::AngleAxisd(-M_PI / 2, Vector3::UnitY()).toRotationMatrix();
  Pose X_ObjectAhead = X_ObjectNow;
  X_ObjectAhead.translation() = Vector3(0.15, 0.0, 0.0);
  Pose X_ObjectSideways = X_ObjectNow;
  X_ObjectSideways.translation() = Vector3(0.2, 0.0, 0.05);
  EXPECT_NEAR(distance_outside_approach(X_ObjectNow, X_ObjectAhead, kApproach_Hand).value, 0.0,
              1e-12);
  EXPECT_NEAR(distance_outside_approach(X_ObjectNow, X_ObjectSideways, kApproach_Hand).value, 1.0,
              1e-12);
}

TEST(ApproachDistance, SaysWhetherTheSolutionIsBehindTheHand) {
  const auto distance = distance_outside_approach(hand_at({0.0, 0.0, 0.0}),
                                                  hand_at({0.0, 0.0, -0.02}), kApproach_Hand);
  EXPECT_FALSE(distance.ahead);
}

}  // namespace
