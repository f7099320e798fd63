// Each built-in hand's finger drive, as its description says: the Barrett's
// worm drives self-lock at its 0.5 N m closing torque; the human, DLR and
// Robonaut hands are backdrivable and close each joint with its URDF effort
// limit. A bare URDF gets the conservative reading: backdrivable.
#include <gtest/gtest.h>

#include <string>

#include "planner/models/hand_loader.hpp"

namespace planner::models {
namespace {

TEST(FingerDrive, BarrettSelfLocksAtItsBreakawayTorque) {
  const HandModel hand = load_hand("barrett");
  EXPECT_EQ(hand.finger_drive().type, FingerDrive::Type::self_locking);
  ASSERT_TRUE(hand.finger_drive().joint_torque_nm.has_value());
  const int distal = hand.joint_index("f2_distal");
  ASSERT_GE(distal, 0);
  EXPECT_DOUBLE_EQ(hand.joint_closing_torque_nm(static_cast<std::size_t>(distal)), 0.5);
}

TEST(FingerDrive, OtherHandsAreBackdrivableWithTheirUrdfEfforts) {
  for (const std::string name : {"human", "dlr", "robonaut"}) {
    const HandModel hand = load_hand(name);
    EXPECT_EQ(hand.finger_drive().type, FingerDrive::Type::backdrivable) << name;
    EXPECT_FALSE(hand.finger_drive().joint_torque_nm.has_value()) << name;
    for (const Dof& dof : hand.dofs()) {
      if (dof.closing_velocity_per_s == 0.0) {
        continue;
      }
      for (const JointCoupling& coupling : dof.joints) {
        const auto joint = static_cast<std::size_t>(coupling.joint);
        EXPECT_GT(hand.joint_closing_torque_nm(joint), 0.0) << name << " " << dof.name;
        EXPECT_DOUBLE_EQ(hand.joint_closing_torque_nm(joint), hand.joints()[joint].effort);
      }
    }
  }
}

TEST(FingerDrive, HumanTorquesAreTwentyNewtonsAtTheFingertip) {
  // make_hands.py: effort = 20 N x the joint's distance to the straight
  // finger's tip; the index's MCP carries 40 + 23 + 18 mm.
  const HandModel hand = load_hand("human");
  const int mcp = hand.joint_index("index_j1");
  const int dip = hand.joint_index("index_j3");
  ASSERT_GE(mcp, 0);
  ASSERT_GE(dip, 0);
  EXPECT_NEAR(hand.joints()[static_cast<std::size_t>(mcp)].effort, 20.0 * 0.081, 0.006);
  EXPECT_NEAR(hand.joints()[static_cast<std::size_t>(dip)].effort, 20.0 * 0.018, 0.006);
}

TEST(FingerDrive, BareUrdfIsBackdrivable) {
  const HandModel hand = load_hand(std::string(HAND_DATA_DIR) + "/hands/barrett/barrett.urdf");
  EXPECT_EQ(hand.finger_drive().type, FingerDrive::Type::backdrivable);
  EXPECT_FALSE(hand.finger_drive().joint_torque_nm.has_value());
  EXPECT_DOUBLE_EQ(hand.joints()[0].effort, 2.0);  // the URDF's effort limit
}

}  // namespace
}  // namespace planner::models
