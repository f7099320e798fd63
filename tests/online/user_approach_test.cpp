// The benchmark's user-holdable approach poses: the palm a fixed standoff
// short of the object along the approach, the direction kept where the palm
// can slide to the object, raised only as far as needed where it would run
// into the table first, and the whole open hand clear of everything at the
// start.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "planner/models/collision_world.hpp"
#include "planner/models/hand_loader.hpp"
#include "planner/models/object_set.hpp"
#include "planner/models/ode_thread.hpp"
#include "planner/online/stage2_bench.hpp"
#include "planner/search/approach_space.hpp"
#include "planner/search/posed_hand.hpp"

namespace {

using planner::Pose;
using planner::Vector3;
namespace models = planner::models;
namespace online = planner::online;
namespace search = planner::search;

// What the hand at the planner's start posture touches at a wrist pose.
class HandProbe {
 public:
  HandProbe(const models::HandModel& hand, const models::ObjectModel& object)
      : space_(search::approach_space_for(hand, search::ApproachSpaceConfig{})),
        start_(space_.default_state()),
        posed_(hand),
        world_(hand, object, {.max_contacts_per_pair = 1, .check_self_collision = false}),
        contacts_(64),
        palm_(models::LinkMask{1} << hand.palm_link()) {}

  struct Touches {
    bool object = false;
    bool obstacle = false;
  };

  Touches palm(const Pose& X_ObjectWrist) { return touches(X_ObjectWrist, palm_); }
  Touches whole_hand(const Pose& X_ObjectWrist) {
    return touches(X_ObjectWrist, ~models::LinkMask{0});
  }
  Vector3 approach_axis(const Pose& X_ObjectWrist) const {
    return (X_ObjectWrist * space_.X_HandApproach()).linear().col(2);
  }

 private:
  Touches touches(const Pose& X_ObjectWrist, models::LinkMask links) {
    posed_.place({++placement_id_, start_, space_.amplitudes(start_), X_ObjectWrist});
    const std::size_t count = world_.contacts(posed_.X_ObjectLink(), links, contacts_);
    Touches result;
    for (std::size_t i = 0; i < count; ++i) {
      (contacts_[i].other == models::CollisionContact::Other::obstacle ? result.obstacle
                                                                       : result.object) = true;
    }
    return result;
  }

  search::ApproachSpace space_;
  search::SearchState start_;
  search::PosedHand posed_;
  models::CollisionWorld world_;
  std::vector<models::CollisionContact> contacts_;
  models::LinkMask palm_;
  std::uint64_t placement_id_ = 0;
};

Pose slid(const Pose& X_ObjectWrist, const Vector3& axis, double distance_m) {
  Pose moved = X_ObjectWrist;
  moved.translation() += distance_m * axis;
  return moved;
}

class UserApproach : public ::testing::Test {
 protected:
  const models::OdeThreadScope ode_;
  const models::HandModel hand_ = models::load_hand("barrett");
};

// The cylinder (15 cm high, centre 7.5 cm up) leaves room under the palm:
// the level direction is kept and the palm stops the standoff short of it.
TEST_F(UserApproach, LevelApproachOfATallObjectIsKeptAtTheStandoff) {
  const auto object = models::make_builtin_object("cylinder");
  const online::UserApproach approach = online::user_approach(hand_, object, Vector3(1, 0, 0));
  EXPECT_TRUE(approach.clear);
  EXPECT_FALSE(approach.raised);
  EXPECT_DOUBLE_EQ(approach.elevation_deg, 0.0);
  const Vector3 wrist = approach.X_ObjectWrist.translation() - object.mass.center_of_mass_m;
  EXPECT_NEAR(wrist.normalized().dot(Vector3::UnitX()), 1.0, 1e-9);
  // The palm's front face is 83.5 mm ahead of the wrist (barrett.urdf) and
  // the cylinder's radius 35 mm: the palm touches with the wrist 118.5 mm
  // out, so the start is 80 mm farther (to the 2 mm slide step).
  EXPECT_NEAR(approach.distance_m, 0.1185 + online::kUserApproachStandoff_m, 0.0025);
  EXPECT_NEAR(wrist.norm(), approach.distance_m, 1e-9);
}

// The palm slid the standoff along its approach touches the object, 4 mm
// less does not.
TEST_F(UserApproach, PalmReachesTheObjectAfterTheStandoff) {
  for (const char* name : {"cylinder", "book", "airplane", "torus"}) {
    SCOPED_TRACE(name);
    const auto object = models::make_builtin_object(name);
    HandProbe probe(hand_, object);
    for (const Vector3& from : online::bench_approach_directions()) {
      const online::UserApproach approach = online::user_approach(hand_, object, from);
      ASSERT_TRUE(approach.clear);
      const Vector3 axis = probe.approach_axis(approach.X_ObjectWrist);
      const double standoff_m = online::kUserApproachStandoff_m;
      EXPECT_FALSE(probe.palm(slid(approach.X_ObjectWrist, axis, standoff_m - 0.004)).object);
      EXPECT_TRUE(probe.palm(slid(approach.X_ObjectWrist, axis, standoff_m + 0.001)).object);
    }
  }
}

// The 15 cm of `grasp-tool plan` would start the palm inside the airplane's
// wing span; the user-holdable start is farther out.
TEST_F(UserApproach, LargeObjectsStartFartherOut) {
  const auto object = models::make_builtin_object("airplane");
  const online::UserApproach approach = online::user_approach(hand_, object, Vector3(0, 1, 0));
  EXPECT_TRUE(approach.clear);
  EXPECT_GT(approach.distance_m, 0.15 + online::kUserApproachStandoff_m);
}

// The 8 cm sphere's centre is 4 cm up, less than the palm's half-width: the
// level path runs the palm into the table, so the approach is raised, by a
// few 5-degree steps, not to the top.
TEST_F(UserApproach, LevelApproachOfALowObjectIsRaisedJustEnough) {
  const auto object = models::make_builtin_object("sphere");
  const online::UserApproach approach = online::user_approach(hand_, object, Vector3(0, 1, 0));
  EXPECT_TRUE(approach.clear);
  EXPECT_TRUE(approach.raised);
  EXPECT_GT(approach.elevation_deg, 0.0);
  EXPECT_LE(approach.elevation_deg, 30.0);
  // Same azimuth (towards +y), higher up.
  const Vector3 wrist = approach.X_ObjectWrist.translation() - object.mass.center_of_mass_m;
  EXPECT_NEAR(wrist.norm(), approach.distance_m, 1e-9);
  EXPECT_NEAR(wrist.x(), 0.0, 1e-9);
  EXPECT_GT(wrist.y(), 0.0);
  EXPECT_NEAR(wrist.z() / wrist.norm(), std::sin(approach.elevation_deg * M_PI / 180.0), 1e-9);
}

TEST_F(UserApproach, FromAboveIsKept) {
  const auto object = models::make_builtin_object("sphere");
  const online::UserApproach approach = online::user_approach(hand_, object, Vector3(0, 0, 1));
  EXPECT_TRUE(approach.clear);
  EXPECT_FALSE(approach.raised);
  EXPECT_NEAR(approach.elevation_deg, 90.0, 1e-9);
}

// Every bench approach of every built-in object starts with the palm
// touching neither the object nor the table or stand, and with the open
// fingers (the planner's start posture) clear of the compact objects: they
// reach about 16 mm ahead of the palm there. (On wide objects, the book,
// bottle, flask, mug and airplane, the open fingers spread ~15 cm to the
// sides and may rest on them at the start: the planner shapes them.)
TEST_F(UserApproach, ThePalmStartsClearOfEverything) {
  for (const models::BuiltinObjectInfo& info : models::builtin_objects()) {
    const std::string name(info.name);
    SCOPED_TRACE(name);
    const auto object = models::make_builtin_object(name);
    HandProbe probe(hand_, object);
    for (const Vector3& from : online::bench_approach_directions()) {
      const online::UserApproach approach = online::user_approach(hand_, object, from);
      ASSERT_TRUE(approach.clear);
      const HandProbe::Touches palm = probe.palm(approach.X_ObjectWrist);
      EXPECT_FALSE(palm.object) << "from " << from.transpose();
      EXPECT_FALSE(palm.obstacle) << "from " << from.transpose();
      const bool compact = name == "box" || name == "cylinder" || name == "sphere" ||
                           name == "capsule" || name == "cone" || name == "glass";
      if (compact) {
        EXPECT_FALSE(probe.whole_hand(approach.X_ObjectWrist).object)
            << "from " << from.transpose();
      }
    }
  }
}

}  // namespace
