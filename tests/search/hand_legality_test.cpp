// The stage-1 legality check on the Barrett hand over the built-in box (on a
// table): the distance-field cull decides clear and penetrating states
// without ODE and never calls legal what ODE finds colliding.
#include "planner/search/hand_legality.hpp"

#include <gtest/gtest.h>

#include "barrett_scene.hpp"
#include "planner/models/collision_world.hpp"
#include "planner/models/object_set.hpp"
#include "planner/models/ode_thread.hpp"
#include "planner/search/random.hpp"

namespace planner::search {
namespace {

class BarrettOverBox : public ::testing::Test {
 protected:
  models::OdeThreadScope ode;
  models::HandModel hand = models::load_hand("barrett");
  models::ObjectModel box = models::make_builtin_object("box");  // 6 x 8 x 12 cm, top z = 0.12
  models::SignedDistanceField field{box.mesh};
  models::CollisionWorld world{hand, box};
  PosedHand posed{hand};
  HandLegality legality{posed, world, field, box};
  SearchState state;
  Pose X_ObjectHand = Pose::Identity();
  std::uint64_t placement_id = 0;

  HandPlacement placement(double spread_amplitude, double close_amplitude, const Pose& X) {
    state.values[0] = spread_amplitude;
    state.values[1] = close_amplitude;
    X_ObjectHand = X;
    return {++placement_id, state, std::span<const double>(state.values.data(), 2), X_ObjectHand};
  }
};

TEST_F(BarrettOverBox, AFarHandIsLegalWithoutAskingOde) {
  EXPECT_TRUE(
      legality.is_legal(placement(0, 0, search_test::hand_facing_down(Vector3(0, 0, 0.4)))));
  EXPECT_EQ(legality.statistics().decided_clear, 1u);
  EXPECT_EQ(legality.statistics().ode_queries, 0u);
}

TEST_F(BarrettOverBox, APalmDeepInsideTheBoxIsIllegalWithoutAskingOde) {
  // Palm surface 5 cm below the top: the palm box is wholly inside.
  EXPECT_FALSE(
      legality.is_legal(placement(0, 0, search_test::hand_facing_down(Vector3(0, 0, 0.07)))));
  EXPECT_EQ(legality.statistics().decided_penetrating, 1u);
  EXPECT_EQ(legality.statistics().ode_queries, 0u);
}

TEST_F(BarrettOverBox, AHandThroughTheTableIsIllegal) {
  // Beside the box, palm 1 cm under the table top.
  EXPECT_FALSE(
      legality.is_legal(placement(0, 0, search_test::hand_facing_down(Vector3(0.2, 0, -0.01)))));
}

TEST_F(BarrettOverBox, NearContactStatesAreDecidedByOde) {
  // Knuckles 5 mm above the top: near enough that only ODE can tell.
  EXPECT_TRUE(legality.is_legal(
      placement(0, -1.0, search_test::hand_facing_down(Vector3(0, 0, 0.12 + 0.0205)))));
  EXPECT_EQ(legality.statistics().ode_queries, 1u);
  EXPECT_FALSE(legality.is_legal(
      placement(0, -1.0, search_test::hand_facing_down(Vector3(0, 0, 0.12 + 0.0145)))));
  EXPECT_EQ(legality.statistics().ode_collisions, 1u);
}

TEST_F(BarrettOverBox, TheCullNeverCallsLegalWhatOdeFindsColliding) {
  Xoshiro256 random(11);
  int ode_collisions = 0;
  int culled_queries = 0;
  for (int i = 0; i < 3000; ++i) {
    const Vector3 palm(0.15 * (random.uniform01() - 0.5), 0.15 * (random.uniform01() - 0.5),
                       0.03 + 0.15 * random.uniform01());
    const Pose X = search_test::hand_facing_down(palm, 1.2 * (random.uniform01() - 0.5));
    const HandPlacement p =
        placement(-1.0 + 3.0 * random.uniform01(), -1.3 + 4.0 * random.uniform01(), X);
    const bool legal = legality.is_legal(p);
    const bool ode_collides = world.hand_collides(posed.X_ObjectLink());
    ode_collisions += ode_collides ? 1 : 0;
    if (ode_collides) {
      EXPECT_FALSE(legal) << "state " << i;
    }
  }
  culled_queries = static_cast<int>(legality.statistics().decided_clear +
                                    legality.statistics().decided_penetrating);
  // The sample is meant to exercise both sides and the cull. (2702 of the
  // 3000 collide since hand_collides stopped missing box-box contacts with
  // the table and between fingers, against fewer than 2700 before.)
  EXPECT_GT(ode_collisions, 300);
  EXPECT_LT(ode_collisions, 2900);
  EXPECT_GT(culled_queries, 300);
}

}  // namespace
}  // namespace planner::search
