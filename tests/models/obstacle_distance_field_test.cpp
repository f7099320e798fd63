// Signed distances to a rotated box and a z-axis cylinder at points worked
// out by hand: negative inside, zero on the surface, positive outside.
#include "planner/models/obstacle_distance_field.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <random>
#include <vector>

#include "test_support/allocation_counter.hpp"

namespace planner::models {
namespace {

constexpr double kRoundoff_m = 1e-12;

// 0.2 x 0.4 x 0.6 m (half edges 0.1, 0.2, 0.3) centred at object (1, 0, 0)
// and turned 90 degrees about z, so its y edge lies along object -x: a point
// at object (1 + a, b, c) sits at box (b, -a, c).
Obstacle rotated_box() {
  Obstacle box;
  box.name = "box";
  box.shape = Obstacle::Shape::box;
  box.box_size_m = Vector3(0.2, 0.4, 0.6);
  box.X_ObjectObstacle = Eigen::Translation3d(1.0, 0.0, 0.0) *
                         Eigen::AngleAxisd(std::numbers::pi / 2.0, Vector3::UnitZ());
  return box;
}

// Radius 0.05 m, height 0.2 m (half height 0.1), centred at object (0, 0, -0.1).
Obstacle cylinder() {
  Obstacle cylinder;
  cylinder.name = "cylinder";
  cylinder.shape = Obstacle::Shape::cylinder;
  cylinder.radius_m = 0.05;
  cylinder.height_m = 0.2;
  cylinder.X_ObjectObstacle = Pose(Eigen::Translation3d(0.0, 0.0, -0.1));
  return cylinder;
}

TEST(ObstacleDistanceField, BoxDistanceIsNegativeInsideAndPositiveOutside) {
  const std::vector<Obstacle> obstacles = {rotated_box()};
  const ObstacleDistanceField field(obstacles);
  // Centre: the nearest face is the 0.1 half edge.
  EXPECT_NEAR(field.signed_distance(Vector3(1.0, 0.0, 0.0)), -0.1, kRoundoff_m);
  // Box (0, 0, 0.25): 0.05 below the top face.
  EXPECT_NEAR(field.signed_distance(Vector3(1.0, 0.0, 0.25)), -0.05, kRoundoff_m);
  // Box (0, -0.25, 0): 0.05 past the 0.2 half edge (0.15 if the turn were ignored).
  EXPECT_NEAR(field.signed_distance(Vector3(1.25, 0.0, 0.0)), 0.05, kRoundoff_m);
  // Box (0.14, -0.23, 0): past the x and y faces by (0.04, 0.03), 0.05 from the edge.
  EXPECT_NEAR(field.signed_distance(Vector3(1.23, 0.14, 0.0)), 0.05, kRoundoff_m);
  // Box (0.1, 0, 0): on the face.
  EXPECT_NEAR(field.signed_distance(Vector3(1.0, 0.1, 0.0)), 0.0, kRoundoff_m);
}

TEST(ObstacleDistanceField, CylinderDistanceIsNegativeInsideAndPositiveOutside) {
  const std::vector<Obstacle> obstacles = {cylinder()};
  const ObstacleDistanceField field(obstacles);
  // Centre: the side is nearer (0.05) than the caps (0.1).
  EXPECT_NEAR(field.signed_distance(Vector3(0.0, 0.0, -0.1)), -0.05, kRoundoff_m);
  // Cylinder (0, 0, 0.08): 0.02 below the top cap.
  EXPECT_NEAR(field.signed_distance(Vector3(0.0, 0.0, -0.02)), -0.02, kRoundoff_m);
  // 0.1 from the axis (a 6-8-10 triangle) at mid height: 0.05 past the side.
  EXPECT_NEAR(field.signed_distance(Vector3(0.06, 0.08, -0.1)), 0.05, kRoundoff_m);
  // On the top cap.
  EXPECT_NEAR(field.signed_distance(Vector3(0.0, 0.0, 0.0)), 0.0, kRoundoff_m);
  // On the axis 0.1 above the top cap.
  EXPECT_NEAR(field.signed_distance(Vector3(0.0, 0.0, 0.1)), 0.1, kRoundoff_m);
  // Cylinder (0.08, 0, 0.14): 0.03 out and 0.04 up from the rim, 0.05 from it.
  EXPECT_NEAR(field.signed_distance(Vector3(0.08, 0.0, 0.04)), 0.05, kRoundoff_m);
}

TEST(ObstacleDistanceField, TheNearestObstacleDecides) {
  const std::vector<Obstacle> obstacles = {rotated_box(), cylinder()};
  const ObstacleDistanceField field(obstacles);
  // 0.05 past the cylinder's side and 0.74 from the box (its face at object x = 0.8).
  EXPECT_NEAR(field.signed_distance(Vector3(0.06, 0.08, -0.1)), 0.05, kRoundoff_m);
  EXPECT_NEAR(field.signed_distance(Vector3(1.25, 0.0, 0.0)), 0.05, kRoundoff_m);
  EXPECT_NEAR(field.signed_distance(Vector3(1.0, 0.0, 0.0)), -0.1, kRoundoff_m);
}

TEST(ObstacleDistanceField, ContainsOnlyPointsStrictlyInside) {
  const std::vector<Obstacle> obstacles = {rotated_box(), cylinder()};
  const ObstacleDistanceField field(obstacles);
  EXPECT_TRUE(field.contains(Vector3(1.0, 0.0, 0.25)));
  EXPECT_TRUE(field.contains(Vector3(0.0, 0.0, -0.02)));
  EXPECT_FALSE(field.contains(Vector3(0.0, 0.0, 0.0)));  // on the cylinder's top cap
  EXPECT_FALSE(field.contains(Vector3(0.5, 0.0, 0.0)));
}

TEST(ObstacleDistanceField, ContainsIsExactlyANegativeSignedDistance) {
  // contains() skips the norms of signed_distance(); it must still agree
  // everywhere, on the surfaces and edges too (points snapped onto them).
  const std::vector<Obstacle> obstacles = {rotated_box(), cylinder()};
  const ObstacleDistanceField field(obstacles);
  std::mt19937 random(84);
  std::uniform_real_distribution<double> coordinate(-0.3, 1.4);
  std::uniform_int_distribution<int> snap(0, 5);
  const std::vector<double> surface_values = {-0.3, -0.2, -0.1, -0.05, 0.0, 0.05, 0.1,
                                              0.2,  0.3,  0.8,  0.9,   1.1, 1.2};
  int inside = 0;
  for (int i = 0; i < 20000; ++i) {
    Vector3 p(coordinate(random), coordinate(random) - 0.55, coordinate(random) - 0.55);
    for (int axis = 0; axis < 3; ++axis) {
      if (snap(random) == 0) {
        p[axis] = surface_values[static_cast<std::size_t>(random() % surface_values.size())];
      }
    }
    const bool expected = field.signed_distance(p) < 0.0;
    ASSERT_EQ(field.contains(p), expected) << p.transpose();
    inside += expected ? 1 : 0;
  }
  EXPECT_GT(inside, 200);
}

TEST(ObstacleDistanceField, WithoutObstaclesEveryPointIsInfinitelyFar) {
  const ObstacleDistanceField field(std::vector<Obstacle>{});
  EXPECT_TRUE(field.empty());
  EXPECT_EQ(field.signed_distance(Vector3::Zero()), std::numeric_limits<double>::infinity());
  EXPECT_FALSE(field.contains(Vector3::Zero()));
}

TEST(ObstacleDistanceField, QueriesAllocateNothing) {
  const std::vector<Obstacle> obstacles = {rotated_box(), cylinder()};
  const ObstacleDistanceField field(obstacles);
  double sum = 0.0;
  int inside = 0;
  test_support::AllocationScope scope;
  for (int i = 0; i < 1000; ++i) {
    const Vector3 p(0.002 * i, 0.0, 0.0);
    sum += field.signed_distance(p);
    inside += field.contains(p) ? 1 : 0;
  }
  EXPECT_EQ(scope.allocations(), 0u);
  EXPECT_TRUE(std::isfinite(sum));
  EXPECT_GT(inside, 0);
}

}  // namespace
}  // namespace planner::models
