// Hand loading and the real-time properties of the hand queries.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <random>
#include <vector>

#include "planner/models/hand_loader.hpp"
#include "test_support/allocation_counter.hpp"

namespace planner::models {
namespace {

TEST(HandModel, ForwardKinematicsAndContactsAllocateNothing) {
  const HandModel hand = load_hand("barrett");
  std::vector<Pose> X_ObjectLink(hand.link_count());
  std::vector<SurfacePoint> contacts(hand.virtual_contacts().size());
  std::array<double, 4> dofs{};
  std::array<double, 8> joints{};
  const std::array<double, 2> amplitudes = {0.3, -0.2};
  const double nan = std::nan("");
  const std::array<double, 4> breakaway_at = {nan, 0.5, nan, nan};
  Pose X_ObjectHand = Pose::Identity();
  X_ObjectHand.translation() = Vector3(0.0, 0.0, 0.2);
  test_support::AllocationScope scope;
  bool ok = hand.amplitudes_to_dofs(amplitudes, dofs);
  ok = ok && hand.forward_kinematics(dofs, X_ObjectHand, X_ObjectLink);
  ok = ok && hand.dofs_to_joints(dofs, breakaway_at, joints);
  ok = ok && hand.forward_kinematics_joints(joints, X_ObjectHand, X_ObjectLink);
  ok = ok && hand.virtual_contact_points(X_ObjectLink, contacts);
  EXPECT_EQ(scope.allocations(), 0u);
  EXPECT_TRUE(ok);
}

TEST(HandModel, BareUrdfGetsOneDofPerIndependentJointAndFollowsMimics) {
  const HandModel hand = load_hand(std::string(HAND_DATA_DIR) + "/hands/barrett/barrett.urdf");
  // f2_spread mimics f1_spread; the distal joints mimic the proximal ones.
  EXPECT_EQ(hand.joint_count(), 8u);
  ASSERT_EQ(hand.dof_count(), 4u);
  std::vector<double> dofs(4, 0.0);
  dofs[static_cast<std::size_t>(hand.dof_index("f1_spread"))] = 0.5;
  dofs[static_cast<std::size_t>(hand.dof_index("f3_proximal"))] = 0.9;
  std::vector<double> joints(8);
  ASSERT_TRUE(hand.dofs_to_joints(dofs, joints));
  EXPECT_DOUBLE_EQ(joints[static_cast<std::size_t>(hand.joint_index("f2_spread"))], 0.5);
  EXPECT_NEAR(joints[static_cast<std::size_t>(hand.joint_index("f3_distal"))], 0.3, 1e-9);
}

TEST(HandModel, BarrettSelfCollisionPairsSkipAdjacentLinks) {
  const HandModel hand = load_hand("barrett");
  ASSERT_FALSE(hand.self_collision_pairs().empty());
  const int f1_distal = hand.link_index("f1_distal");
  const int f2_distal = hand.link_index("f2_distal");
  const int f1_proximal = hand.link_index("f1_proximal");
  bool fingers_checked = false;
  for (const auto& [a, b] : hand.self_collision_pairs()) {
    EXPECT_FALSE((a == f1_proximal && b == f1_distal) || (a == f1_distal && b == f1_proximal));
    fingers_checked |= (a == f1_distal && b == f2_distal) || (a == f2_distal && b == f1_distal);
  }
  EXPECT_TRUE(fingers_checked);
}

TEST(HandModel, ApproachFrameIsOnThePalmFacingOut) {
  const HandModel hand = load_hand("barrett");
  EXPECT_EQ(hand.links()[static_cast<std::size_t>(hand.palm_link())].name, "palm");
  EXPECT_NEAR(hand.X_HandApproach().translation().z(), 0.0835, 1e-12);
  EXPECT_TRUE(hand.X_HandApproach().linear().isIdentity(1e-12));
  EXPECT_EQ(hand.description().fingertip_material, "rubber");
}

TEST(HandModel, UnknownHandNameListsTheBuiltins) {
  try {
    load_hand("octopus");
    FAIL() << "expected an error";
  } catch (const std::runtime_error& error) {
    EXPECT_NE(std::string(error.what()).find("barrett"), std::string::npos) << error.what();
  }
}

TEST(HandModel, UpdatingTheKinematicsEqualsAFullPassBitForBit) {
  // The closing forecast moves a few joints per step and recomputes only
  // the links that moved; its poses must be a full pass's exactly.
  for (const char* name : {"barrett", "human"}) {
    const HandModel hand = load_hand(name);
    std::mt19937 random(19);
    std::uniform_real_distribution<double> value(-0.5, 1.5);
    std::uniform_int_distribution<std::size_t> pick(0, hand.joint_count() - 1);
    const Pose X_ObjectHand(Eigen::Translation3d(0.1, -0.2, 0.3) *
                            Eigen::AngleAxisd(0.7, Vector3(1, 2, 3).normalized()));
    std::vector<double> joints(hand.joint_count(), 0.2);
    std::vector<double> previous = joints;
    std::vector<Pose> updated(hand.link_count(), Pose::Identity());
    std::vector<Pose> full(hand.link_count(), Pose::Identity());
    std::vector<std::uint8_t> moved(hand.link_count(), 0);
    ASSERT_TRUE(hand.forward_kinematics_joints(joints, X_ObjectHand, updated));
    for (int step = 0; step < 200; ++step) {
      previous = joints;
      for (int changes = step % 3; changes > 0; --changes) {  // 0, 1 or 2 joints move
        joints[pick(random)] = value(random);
      }
      ASSERT_TRUE(hand.update_kinematics_joints(joints, previous, updated, moved));
      ASSERT_TRUE(hand.forward_kinematics_joints(joints, X_ObjectHand, full));
      for (std::size_t link = 0; link < hand.link_count(); ++link) {
        ASSERT_TRUE(updated[link].matrix() == full[link].matrix()) << name << " link " << link;
      }
    }
  }
}

}  // namespace
}  // namespace planner::models
