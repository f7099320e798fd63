// The approach parameterisation places the hand as the reference does:
// X_ReferenceHand = A * Ry(w2) * Rx(w1) * Tz(d) * A^-1, pivoting on the
// approach point, and express() inverts it.
#include "planner/search/approach_space.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace planner::search {
namespace {

ApproachSpaceConfig offset_approach_config() {
  ApproachSpaceConfig config;
  // An approach point 40 mm in front of the palm, approach along hand +x.
  config.X_HandApproach = Pose::Identity();
  config.X_HandApproach.translation() = Vector3(0.01, 0.02, 0.04);
  config.X_HandApproach.linear() =
      Eigen::AngleAxisd(std::numbers::pi / 2, Vector3::UnitY()).toRotationMatrix();
  return config;
}

TEST(ApproachSpace, DefaultsAreTheReferenceApproachAndEigenSpaces) {
  const ApproachSpace space{ApproachSpaceConfig{}};
  ASSERT_EQ(space.variable_count(), 5u);
  EXPECT_DOUBLE_EQ(space.variable(0).min_value, -4.0);
  EXPECT_DOUBLE_EQ(space.variable(0).max_jump, 2.0);
  const SearchVariable& distance = space.variable(space.distance_index());
  EXPECT_DOUBLE_EQ(distance.min_value, -0.030);
  EXPECT_DOUBLE_EQ(distance.max_value, 0.200);
  EXPECT_DOUBLE_EQ(distance.max_jump, 0.100);
  const SearchVariable& wrist = space.variable(space.wrist1_index());
  EXPECT_NEAR(wrist.max_value, std::numbers::pi / 3, 1e-12);
  EXPECT_NEAR(wrist.max_jump, std::numbers::pi / 6, 1e-12);
}

TEST(ApproachSpace, DistanceMovesTheHandAlongTheApproachDirection) {
  const ApproachSpaceConfig config = offset_approach_config();
  const ApproachSpace space(config);
  SearchState state = space.default_state();
  state.values[space.distance_index()] = 0.05;
  const Pose X_ReferenceHand = space.X_ReferenceHand(state);
  const Vector3 approach_direction_in_hand = config.X_HandApproach.linear().col(2);
  EXPECT_TRUE(X_ReferenceHand.linear().isApprox(Matrix3::Identity(), 1e-12));
  EXPECT_TRUE(X_ReferenceHand.translation().isApprox(0.05 * approach_direction_in_hand, 1e-12));
}

TEST(ApproachSpace, AnglesPivotAboutTheApproachPoint) {
  const ApproachSpaceConfig config = offset_approach_config();
  const ApproachSpace space(config);
  SearchState state = space.default_state();
  state.values[space.wrist1_index()] = 0.4;
  state.values[space.wrist2_index()] = -0.7;
  const Pose X_ReferenceHand = space.X_ReferenceHand(state);
  const Vector3 approach_point = config.X_HandApproach.translation();
  EXPECT_TRUE((X_ReferenceHand * approach_point).isApprox(approach_point, 1e-12));
  // The tilt of the approach axis is acos(cos w1 cos w2).
  const Vector3 axis = config.X_HandApproach.linear().col(2);
  const double tilt = std::acos((X_ReferenceHand.linear() * axis).dot(axis));
  EXPECT_NEAR(tilt, std::acos(std::cos(0.4) * std::cos(-0.7)), 1e-12);
}

TEST(ApproachSpace, ComposesAsRyThenRxThenTz) {
  const ApproachSpace space{ApproachSpaceConfig{}};
  SearchState state = space.default_state();
  state.values[space.distance_index()] = 0.1;
  state.values[space.wrist1_index()] = 0.3;
  state.values[space.wrist2_index()] = 0.5;
  const Pose expected = Pose(Eigen::AngleAxisd(0.5, Vector3::UnitY())) *
                        Pose(Eigen::AngleAxisd(0.3, Vector3::UnitX())) *
                        Pose(Eigen::Translation3d(0, 0, 0.1));
  EXPECT_TRUE(space.X_ReferenceHand(state).isApprox(expected, 1e-12));
}

TEST(ApproachSpace, ExpressInvertsThePlacement) {
  const ApproachSpace space(offset_approach_config());
  SearchState state = space.default_state();
  state.values[space.distance_index()] = 0.12;
  state.values[space.wrist1_index()] = -0.6;
  state.values[space.wrist2_index()] = 0.9;
  SearchState recovered = space.default_state();
  EXPECT_TRUE(space.express(space.X_ReferenceHand(state), recovered));
  for (std::size_t i = 0; i < space.variable_count(); ++i) {
    EXPECT_NEAR(recovered.values[i], state.values[i], 1e-12) << space.variable(i).name;
  }
}

TEST(ApproachSpace, ExpressClampsAnUnreachablePoseAndSaysSo) {
  const ApproachSpace space{ApproachSpaceConfig{}};
  const Pose X_ReferenceHand(Eigen::AngleAxisd(1.5, Vector3::UnitX()));
  SearchState state = space.default_state();
  EXPECT_FALSE(space.express(X_ReferenceHand, state));
  EXPECT_TRUE(space.contains(state));
}

TEST(ApproachSpace, RoundConeKeepsTheCombinedTiltWithinTheHalfAngle) {
  ApproachSpaceConfig config;
  config.round_cone = true;
  const ApproachSpace space(config);
  SearchState state = space.default_state();
  state.values[space.wrist1_index()] = 1.0;
  state.values[space.wrist2_index()] = 1.0;
  EXPECT_FALSE(space.contains(state));
  EXPECT_TRUE(space.shrink_into_cone(state));
  EXPECT_TRUE(space.contains(state));
  EXPECT_NEAR(std::acos(std::cos(state.values[space.wrist1_index()]) *
                        std::cos(state.values[space.wrist2_index()])),
              config.cone_half_angle_rad, 1e-6);
}

TEST(ApproachSpace, ObjectDistanceSetsTheDistanceRangeLikeTheReference) {
  ApproachSpace space{ApproachSpaceConfig{}};
  const double default_m = space.set_object_distance(0.150);
  const SearchVariable& distance = space.variable(space.distance_index());
  EXPECT_DOUBLE_EQ(distance.max_value, 0.150);
  EXPECT_DOUBLE_EQ(default_m, 0.075);
  EXPECT_NEAR(distance.max_jump, 0.33 * 0.180, 1e-12);
}

TEST(ApproachSpace, DistanceIsTheLargestNormalisedDifferenceCircularAware) {
  ApproachSpaceConfig config;
  config.amplitudes[1] = {"circular", -1.0, 1.0, 0.0, 0.5, true};
  const ApproachSpace space(config);
  SearchState a = space.default_state();
  SearchState b = a;
  b.values[0] = a.values[0] + 2.0;  // a quarter of [-4, 4]
  EXPECT_DOUBLE_EQ(space.distance(a, b), 0.25);
  a.values[1] = -0.95;
  b.values[1] = 0.95;  // 0.1 apart the short way round
  EXPECT_DOUBLE_EQ(space.distance(a, b), 0.25);
  b.values[0] = a.values[0];
  EXPECT_NEAR(space.distance(a, b), 0.05, 1e-12);
}

}  // namespace
}  // namespace planner::search
