// The ODE collision world with the Barrett hand over the built-in box
// (6 x 8 x 12 cm, top at z = 0.12 m in the object frame, on a table).
#include "planner/models/collision_world.hpp"

#include <gtest/gtest.h>

#include <array>
#include <numbers>
#include <random>

#include "planner/models/hand_loader.hpp"
#include "planner/models/object_set.hpp"
#include "planner/models/ode_thread.hpp"
#include "test_support/allocation_counter.hpp"
#include "test_support/random_posture.hpp"

namespace planner::models {
namespace {

class BarrettOverBox : public ::testing::Test {
 protected:
  OdeThreadScope ode;
  HandModel hand = load_hand("barrett");
  ObjectModel box = make_builtin_object("box");
  CollisionWorld world{hand, box};
  std::vector<Pose> X_ObjectLink = std::vector<Pose>(hand.link_count());

  // Palm facing down (hand z = -object z); palm surface (hand z = 83.5 mm)
  // at the given height above the object frame.
  void place(double palm_height_m, const std::array<double, 4>& dofs) {
    Pose X_ObjectHand = Pose::Identity();
    X_ObjectHand.linear() =
        Eigen::AngleAxisd(std::numbers::pi, Vector3::UnitX()).toRotationMatrix();
    X_ObjectHand.translation() = Vector3(0.0, 0.0, palm_height_m + 0.0835);
    ASSERT_TRUE(hand.forward_kinematics(dofs, X_ObjectHand, X_ObjectLink));
  }
};

TEST_F(BarrettOverBox, OpenHandThreeCentimetresAboveDoesNotCollide) {
  // The knuckles stand 15.5 mm proud of the palm, so 30 mm clears them.
  place(0.12 + 0.03, {0, 0, 0, 0});
  EXPECT_FALSE(world.hand_collides(X_ObjectLink));
}

TEST_F(BarrettOverBox, PalmBelowTheBoxTopCollides) {
  place(0.11, {0, 0, 0, 0});
  EXPECT_TRUE(world.hand_collides(X_ObjectLink));
  // Masking out every link but a fingertip: that link is clear.
  const auto f3_distal = static_cast<unsigned>(hand.link_index("f3_distal"));
  EXPECT_FALSE(world.hand_collides(X_ObjectLink, LinkMask{1} << f3_distal));
}

TEST(CollisionWorld, PalmPressedIntoABookGivesUpwardContactsWithTheDepth) {
  // The book (16 x 23 x 3.5 cm) is wider than the 89 mm palm, so only its top
  // face is touched. (ODE's trimesh colliders work triangle by triangle: on
  // deep overlaps with side faces, as over the small box, their normals come
  // from those side triangles.)
  OdeThreadScope ode;
  const HandModel hand = load_hand("barrett");
  const ObjectModel book = make_builtin_object("book");
  CollisionWorld world(hand, book);
  Pose X_ObjectHand = Pose::Identity();
  X_ObjectHand.linear() = Eigen::AngleAxisd(std::numbers::pi, Vector3::UnitX()).toRotationMatrix();
  X_ObjectHand.translation() = Vector3(0.0, 0.0, 0.035 - 0.001 + 0.0835);  // 1 mm into the top
  std::vector<Pose> X_ObjectLink(hand.link_count());
  ASSERT_TRUE(hand.forward_kinematics(std::array<double, 4>{}, X_ObjectHand, X_ObjectLink));
  std::array<CollisionContact, 64> contacts{};
  const LinkMask palm_only = LinkMask{1} << hand.palm_link();
  const std::size_t count = world.contacts(X_ObjectLink, palm_only, contacts);
  ASSERT_GT(count, 0u);
  for (std::size_t i = 0; i < count; ++i) {
    EXPECT_EQ(contacts[i].link, hand.palm_link());
    EXPECT_EQ(contacts[i].other, CollisionContact::Other::object);
    EXPECT_GT(contacts[i].normal.z(), 0.99) << i;
    EXPECT_NEAR(contacts[i].depth_m, 0.001, 0.0002) << i;
    EXPECT_NEAR(contacts[i].position_m.z(), 0.035, 0.0015) << i;
    EXPECT_LE(std::abs(contacts[i].position_m.x()), 0.0446) << i;
  }
}

TEST(OdeThreadScope, AnInnerScopeEndingLeavesTheOuterOnesWorldWorking) {
  // A tester thread holds one scope for its closing checks and another for
  // its idle search; the inner one ending must not free the thread's ODE
  // data. (Debian's ODE, without ODE_EXT_mt_collisions, keeps no real
  // per-thread data, so the collision checks below would pass either way;
  // the depth is what shows only the outermost scope set up.)
  ASSERT_EQ(OdeThreadScope::depth_on_this_thread(), 0);
  OdeThreadScope outer;
  EXPECT_EQ(OdeThreadScope::depth_on_this_thread(), 1);
  const HandModel hand = load_hand("barrett");
  const ObjectModel box = make_builtin_object("box");
  CollisionWorld world(hand, box);
  {
    const OdeThreadScope inner;
    EXPECT_EQ(OdeThreadScope::depth_on_this_thread(), 2);
  }
  EXPECT_EQ(OdeThreadScope::depth_on_this_thread(), 1);
  Pose X_ObjectHand = Pose::Identity();
  X_ObjectHand.linear() = Eigen::AngleAxisd(std::numbers::pi, Vector3::UnitX()).toRotationMatrix();
  std::vector<Pose> X_ObjectLink(hand.link_count());
  X_ObjectHand.translation() = Vector3(0.0, 0.0, 0.11 + 0.0835);  // palm 1 cm into the box
  ASSERT_TRUE(hand.forward_kinematics(std::array<double, 4>{}, X_ObjectHand, X_ObjectLink));
  EXPECT_TRUE(world.hand_collides(X_ObjectLink));
  { const OdeThreadScope inner; }
  X_ObjectHand.translation() = Vector3(0.0, 0.0, 0.15 + 0.0835);
  ASSERT_TRUE(hand.forward_kinematics(std::array<double, 4>{}, X_ObjectHand, X_ObjectLink));
  EXPECT_FALSE(world.hand_collides(X_ObjectLink));
}

TEST_F(BarrettOverBox, HandBelowTheTableTopHitsTheTable) {
  Pose X_ObjectHand = Pose::Identity();
  X_ObjectHand.translation() = Vector3(0.3, 0.0, -0.05);  // beside the box, in the table
  ASSERT_TRUE(hand.forward_kinematics(std::array<double, 4>{}, X_ObjectHand, X_ObjectLink));
  std::array<CollisionContact, 16> contacts{};
  const std::size_t count = world.contacts(X_ObjectLink, kAllLinks, contacts);
  ASSERT_GT(count, 0u);
  EXPECT_EQ(contacts[0].other, CollisionContact::Other::obstacle);
  EXPECT_EQ(world.obstacle_count(), 1u);
}

TEST_F(BarrettOverBox, CrossedFingersCollideWithEachOther) {
  // Spread 90 deg puts F1 and F2 face to face; fully closed (140 deg) their
  // tips reach 11.6 mm past the palm centre each, so the distal links cross.
  Pose far = Pose::Identity();
  far.translation() = Vector3(0.0, 0.0, 1.0);
  const std::array<double, 4> crossed = {std::numbers::pi / 2, 2.4434, 2.4434, 0.0};
  ASSERT_TRUE(hand.forward_kinematics(crossed, far, X_ObjectLink));
  EXPECT_TRUE(world.hand_collides(X_ObjectLink));
  const std::array<double, 4> half = {std::numbers::pi / 2, 1.0, 1.0, 0.0};
  ASSERT_TRUE(hand.forward_kinematics(half, far, X_ObjectLink));
  EXPECT_FALSE(world.hand_collides(X_ObjectLink));
}

TEST_F(BarrettOverBox, HandCollidesAgreesWithContactsOnRandomPosturesIntoTheTableAndItself) {
  // hand_collides (one contact asked) must answer what contacts() finds,
  // link by link: ODE 0.16's box-box collider misses deep penetrations when
  // asked with CONTACTS_UNIMPORTANT, which let fingertips sink 5-15 mm into
  // the table and through each other.
  std::mt19937_64 random(3);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::normal_distribution<double> normal;
  std::vector<CollisionContact> contacts(256);
  std::size_t colliding = 0;
  for (int trial = 0; trial < 400; ++trial) {
    std::array<double, 4> dofs{};
    test_support::random_dofs(hand, random, unit, dofs);
    Pose X_ObjectHand = Pose::Identity();
    X_ObjectHand.linear() = test_support::random_rotation(random, normal);
    // Around the box's foot, where links reach into the table.
    X_ObjectHand.translation() =
        Vector3(0.2 * (unit(random) - 0.5), 0.2 * (unit(random) - 0.5), 0.12 * unit(random) - 0.02);
    ASSERT_TRUE(hand.forward_kinematics(dofs, X_ObjectHand, X_ObjectLink));
    for (std::size_t link = 0; link < hand.link_count(); ++link) {
      const LinkMask mask = LinkMask{1} << link;
      const bool any_contact = world.contacts(X_ObjectLink, mask, contacts) > 0;
      EXPECT_EQ(world.hand_collides(X_ObjectLink, mask), any_contact)
          << "trial " << trial << " link " << hand.links()[link].name;
      colliding += any_contact ? 1 : 0;
    }
  }
  EXPECT_GT(colliding, 200u);  // many of the postures do collide
}

TEST_F(BarrettOverBox, QueriesAllocateNothingAfterWarmUp) {
  std::array<CollisionContact, 64> contacts{};
  place(0.115, {0, 0, 0, 0});
  (void)world.hand_collides(X_ObjectLink);
  (void)world.contacts(X_ObjectLink, kAllLinks, contacts);
  test_support::AllocationScope scope;
  std::size_t total = 0;
  for (int step = 0; step < 50; ++step) {
    place(0.10 + 0.001 * step, {0, 0.02 * step, 0.02 * step, 0.02 * step});
    total += world.hand_collides(X_ObjectLink) ? 1 : 0;
    total += world.contacts(X_ObjectLink, kAllLinks, contacts);
  }
  EXPECT_EQ(scope.allocations(), 0u);
  EXPECT_GT(total, 0u);
}

}  // namespace
}  // namespace planner::models
