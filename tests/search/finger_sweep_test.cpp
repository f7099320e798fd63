// The closing forecast of the stage-1 energy on the Barrett hand beside the
// built-in cylinder on its table: a level approach with a wide spread swings
// finger 1 into the table (the stage-2 closings of such pre-grasps touched
// the table), a zero spread closes it on the object, and the same pose
// without the table closes on the object; far from everything the fingers
// close to their limits or into each other, and a forecast jam is one ODE
// sees too.
#include "planner/search/finger_sweep.hpp"

#include <gtest/gtest.h>

#include <numbers>
#include <vector>

#include "planner/models/collision_world.hpp"
#include "planner/models/hand_loader.hpp"
#include "planner/models/object_set.hpp"
#include "planner/models/ode_thread.hpp"

namespace planner::search {
namespace {

struct CylinderScene {
  models::HandModel hand = models::load_hand("barrett");
  models::ObjectModel cylinder = models::make_builtin_object("cylinder");
  models::SignedDistanceField field{cylinder.mesh};
};

class BarrettBesideCylinder : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { scene_ = new CylinderScene(); }
  static void TearDownTestSuite() {
    delete scene_;
    scene_ = nullptr;
  }
  static CylinderScene* scene_;

  // Palm facing -x (the Barrett approach is hand +z), hand x up (object +z),
  // the hand frame `distance_m` from the cylinder axis at `height_m`.
  static Pose level_approach(double height_m, double distance_m) {
    Pose X_ObjectHand = Pose::Identity();
    X_ObjectHand.linear().col(0) = Vector3::UnitZ();
    X_ObjectHand.linear().col(1) = Vector3::UnitY();
    X_ObjectHand.linear().col(2) = -Vector3::UnitX();
    X_ObjectHand.translation() = Vector3(distance_m, 0.0, height_m);
    return X_ObjectHand;
  }
};

CylinderScene* BarrettBesideCylinder::scene_ = nullptr;

constexpr std::size_t kSpread = 0;
constexpr std::size_t kFinger1 = 1;

TEST_F(BarrettBesideCylinder, AWideSpreadSwingsFingerOneIntoTheTable) {
  FingerSweep sweep(scene_->hand, scene_->field, scene_->cylinder);
  ASSERT_TRUE(sweep.has_obstacles());
  const Pose X_ObjectHand = level_approach(0.05, 0.12);
  const std::vector<double> wide = {std::numbers::pi / 2.0, 0.0, 0.0, 0.0};
  const std::span<const SweepStop> stops = sweep.sweep(wide, X_ObjectHand);
  EXPECT_EQ(stops[kSpread], SweepStop::not_closing);
  EXPECT_EQ(stops[kFinger1], SweepStop::obstacle);

  const std::vector<double> narrow = {0.0, 0.0, 0.0, 0.0};
  EXPECT_EQ(sweep.sweep(narrow, X_ObjectHand)[kFinger1], SweepStop::object);
}

TEST_F(BarrettBesideCylinder, WithoutTheTableTheSameFingerReachesTheObject) {
  models::ObjectModel bare = scene_->cylinder;
  bare.obstacles.clear();
  FingerSweep sweep(scene_->hand, scene_->field, bare);
  EXPECT_FALSE(sweep.has_obstacles());
  const std::vector<double> wide = {std::numbers::pi / 2.0, 0.0, 0.0, 0.0};
  EXPECT_EQ(sweep.sweep(wide, level_approach(0.05, 0.12))[kFinger1], SweepStop::object);
}

TEST_F(BarrettBesideCylinder, FarAwayFingersCloseToTheirLimitsOrIntoEachOther) {
  const models::OdeThreadScope ode;
  models::CollisionWorld world(scene_->hand, scene_->cylinder);
  FingerSweep sweep(scene_->hand, scene_->field, scene_->cylinder);
  const Pose X_ObjectHand = level_approach(0.5, 1.0);
  std::vector<Pose> X_ObjectLink(scene_->hand.link_count());
  std::size_t jammed_spreads = 0;
  for (int eighth = 0; eighth <= 8; ++eighth) {
    const double spread = std::numbers::pi * eighth / 8.0;
    const std::vector<double> open = {spread, 0.0, 0.0, 0.0};
    const std::span<const SweepStop> stops = sweep.sweep(open, X_ObjectHand);
    bool jammed = false;
    for (std::size_t dof = 1; dof < 4; ++dof) {
      EXPECT_TRUE(stops[dof] == SweepStop::limit || stops[dof] == SweepStop::finger)
          << "spread " << spread << " dof " << dof;
      jammed = jammed || stops[dof] == SweepStop::finger;
    }
    jammed_spreads += jammed ? 1 : 0;
    // Ground truth: ODE on the fully closed hand, with nothing else near.
    std::vector<double> closed = open;
    for (std::size_t dof = 1; dof < 4; ++dof) {
      closed[dof] = scene_->hand.dofs()[dof].upper;
    }
    ASSERT_TRUE(scene_->hand.forward_kinematics(closed, X_ObjectHand, X_ObjectLink));
    // A forecast jam is a real one. (The converse does not hold: the
    // inscribed capsules miss fingertips that only graze at the limit, as
    // at spread 0 and pi; both count as fingers missing the object.)
    if (jammed) {
      EXPECT_TRUE(world.hand_collides(X_ObjectLink)) << "spread " << spread;
    }
  }
  EXPECT_GE(jammed_spreads, 1u);
}

}  // namespace
}  // namespace planner::search
