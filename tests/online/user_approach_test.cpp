// The benchmark's user-holdable approach poses: kept where the palm can
// slide to the object, raised only as far as needed where it would run into
// the table first.
#include <gtest/gtest.h>

#include "planner/models/hand_loader.hpp"
#include "planner/models/object_set.hpp"
#include "planner/models/ode_thread.hpp"
#include "planner/online/stage2_bench.hpp"

namespace {

using planner::Vector3;

class UserApproach : public ::testing::Test {
 protected:
  const planner::models::OdeThreadScope ode_;
  const planner::models::HandModel hand_ = planner::models::load_hand("barrett");
};

// The cylinder (15 cm high, centre 7.5 cm up) leaves room under the palm.
TEST_F(UserApproach, LevelApproachOfATallObjectIsKept) {
  const auto object = planner::models::make_builtin_object("cylinder");
  const planner::online::UserApproach approach =
      planner::online::user_approach(hand_, object, Vector3(1, 0, 0));
  EXPECT_TRUE(approach.clear);
  EXPECT_FALSE(approach.moved);
  EXPECT_DOUBLE_EQ(approach.elevation_deg, 0.0);
  EXPECT_TRUE(approach.X_ObjectWrist.isApprox(
      planner::online::wrist_pose_towards(hand_, object.mass.center_of_mass_m, Vector3(1, 0, 0))));
}

// The 8 cm sphere's centre is 4 cm up, less than the palm's half-width: the
// level path runs the palm into the table, so the approach is raised, by a
// few 5-degree steps, not to the top.
TEST_F(UserApproach, LevelApproachOfALowObjectIsRaisedJustEnough) {
  const auto object = planner::models::make_builtin_object("sphere");
  const planner::online::UserApproach approach =
      planner::online::user_approach(hand_, object, Vector3(0, 1, 0));
  EXPECT_TRUE(approach.clear);
  EXPECT_TRUE(approach.moved);
  EXPECT_GT(approach.elevation_deg, 0.0);
  EXPECT_LE(approach.elevation_deg, 30.0);
  // Still 15 cm from the centre, same azimuth (towards +y), higher up.
  const Vector3 wrist = approach.X_ObjectWrist.translation() - object.mass.center_of_mass_m;
  EXPECT_NEAR(wrist.norm(), 0.15, 1e-9);
  EXPECT_NEAR(wrist.x(), 0.0, 1e-9);
  EXPECT_GT(wrist.y(), 0.0);
  EXPECT_GT(wrist.z(), 0.0);
}

TEST_F(UserApproach, FromAboveIsKept) {
  const auto object = planner::models::make_builtin_object("sphere");
  const planner::online::UserApproach approach =
      planner::online::user_approach(hand_, object, Vector3(0, 0, 1));
  EXPECT_TRUE(approach.clear);
  EXPECT_FALSE(approach.moved);
  EXPECT_NEAR(approach.elevation_deg, 90.0, 1e-9);
}

}  // namespace
