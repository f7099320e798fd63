// The torque-limited weight support against hand-worked statics: a cube
// held by palm contacts (any force) on five faces and one finger contact on
// the sixth, frictionless, so that one direction's load rests on the finger
// alone and its largest force is the tightest joint torque limit over that
// joint's lever arm.
#include "planner/closing/weight_support.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "planner/models/hand_loader.hpp"
#include "planner/models/primitives.hpp"
#include "test_support/allocation_counter.hpp"

namespace {

using planner::Pose;
using planner::Vector3;
using planner::closing::ContactRecord;
using planner::closing::WeightSupport;

struct MidPostureOnCube {
  planner::models::HandModel hand = planner::models::load_hand("barrett");
  planner::models::ObjectModel object =
      planner::models::make_object("cube", planner::models::make_box(Vector3(0.06, 0.06, 0.06)));
  std::vector<Pose> X_ObjectLink;
  int finger_link = -1;

  MidPostureOnCube() {
    std::vector<double> dofs(hand.dof_count());
    for (std::size_t i = 0; i < dofs.size(); ++i) {
      dofs[i] = 0.5 * (hand.dofs()[i].lower + hand.dofs()[i].upper);
    }
    X_ObjectLink.resize(hand.link_count());
    EXPECT_TRUE(hand.forward_kinematics(dofs, Pose::Identity(), X_ObjectLink));
    // A distal link: two movable joints between it and the palm.
    for (std::size_t link = 0; link < hand.link_count() && finger_link < 0; ++link) {
      const int parent = hand.links()[link].parent_link;
      if (hand.links()[link].joint >= 0 && parent >= 0 &&
          hand.links()[static_cast<std::size_t>(parent)].joint >= 0) {
        finger_link = static_cast<int>(link);
      }
    }
    EXPECT_GE(finger_link, 0);
  }

  std::vector<ContactRecord> cube_contacts(double palm_friction) const {
    const double half = 0.03;
    std::vector<ContactRecord> contacts;
    const auto add = [&](const Vector3& position, const Vector3& normal, int link, double mu) {
      ContactRecord contact;
      contact.position_m = object.mass.center_of_mass_m + position;
      contact.normal = normal;
      contact.link = link;
      contact.friction = mu;
      contacts.push_back(contact);
    };
    add(Vector3(-half, 0, 0), Vector3::UnitX(), -1, palm_friction);
    add(Vector3(0, half, 0), -Vector3::UnitY(), -1, palm_friction);
    add(Vector3(0, -half, 0), Vector3::UnitY(), -1, palm_friction);
    add(Vector3(0, 0, half), -Vector3::UnitZ(), -1, palm_friction);
    add(Vector3(0, 0, -half), Vector3::UnitZ(), -1, palm_friction);
    add(Vector3(half, 0, 0), -Vector3::UnitX(), finger_link, 0.0);
    return contacts;
  }

  // The finger contact's largest normal force: each joint between its link
  // and the palm bounds it by torque limit / lever arm about that joint.
  double finger_force_limit_n(const ContactRecord& contact) const {
    double limit = std::numeric_limits<double>::infinity();
    for (int link = contact.link; link >= 0;
         link = hand.links()[static_cast<std::size_t>(link)].parent_link) {
      const int joint = hand.links()[static_cast<std::size_t>(link)].joint;
      if (joint < 0) {
        continue;
      }
      const Pose& X = X_ObjectLink[static_cast<std::size_t>(link)];
      const Vector3 axis = X.linear() * hand.joints()[static_cast<std::size_t>(joint)].axis;
      const double lever_m =
          std::abs(axis.dot((contact.position_m - X.translation()).cross(contact.normal)));
      if (lever_m > 1e-9) {
        limit = std::min(limit,
                         hand.joint_closing_torque_nm(static_cast<std::size_t>(joint)) / lever_m);
      }
    }
    return limit;
  }
};

TEST(WeightSupport, AFrictionlessFingerContactHoldsUpToItsTorqueLimitOverItsLever) {
  const MidPostureOnCube scene;
  const std::vector<ContactRecord> contacts = scene.cube_contacts(0.0);
  WeightSupport support(scene.hand, scene.object, 16);
  const double expected = scene.finger_force_limit_n(contacts.back()) / support.object_weight_n();
  ASSERT_TRUE(std::isfinite(expected));
  ASSERT_LT(expected, 64.0);
  const double margin = support.margin(contacts, scene.X_ObjectLink, 64.0, 16);
  EXPECT_NEAR(margin, expected, 64.0 / 65536.0 + 1e-3 * expected);
  EXPECT_TRUE(support.supports(contacts, scene.X_ObjectLink, 0.95 * expected));
  EXPECT_FALSE(support.supports(contacts, scene.X_ObjectLink, 1.05 * expected));
}

TEST(WeightSupport, PalmContactsWithFrictionCarryAnyLoad) {
  // Opposed palm contacts squeeze as hard as needed, so their friction holds
  // the load the finger alone could not.
  const MidPostureOnCube scene;
  WeightSupport support(scene.hand, scene.object, 16);
  EXPECT_EQ(support.margin(scene.cube_contacts(0.5), scene.X_ObjectLink, 64.0), 64.0);
}

TEST(WeightSupport, WithoutContactsNothingIsHeldAndAHeavierObjectIsHeldLess) {
  MidPostureOnCube scene;
  WeightSupport support(scene.hand, scene.object, 16);
  EXPECT_EQ(support.margin({}, scene.X_ObjectLink, 8.0), 0.0);
  const double light = support.margin(scene.cube_contacts(0.0), scene.X_ObjectLink, 64.0, 16);
  scene.object.density_kg_per_m3 *= 2.0;
  WeightSupport heavier(scene.hand, scene.object, 16);
  const double heavy = heavier.margin(scene.cube_contacts(0.0), scene.X_ObjectLink, 64.0, 16);
  EXPECT_NEAR(heavy, 0.5 * light, 1e-2 * light);
}

TEST(WeightSupport, ChecksWithoutAllocating) {
  const MidPostureOnCube scene;
  const std::vector<ContactRecord> contacts = scene.cube_contacts(0.3);
  WeightSupport support(scene.hand, scene.object, 16);
  const test_support::AllocationScope counter;
  const double margin = support.margin(contacts, scene.X_ObjectLink, 4.0);
  EXPECT_EQ(counter.allocations(), 0u);
  EXPECT_GT(margin, 0.0);
}

}  // namespace
