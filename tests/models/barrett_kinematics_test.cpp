// Barrett forward kinematics against poses worked out by hand from the DH
// table (devices.md §A): Aw 25, A1 50, A2 70, A3 50, Dw 84 mm, Phi3 42 deg,
// theta1 = r*spread - j*90 deg with r = {-1, 1, 0}, j = {1, 1, -1}.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <numbers>

#include "planner/models/hand_loader.hpp"

namespace planner::models {
namespace {

constexpr double kTolerance_m = 1e-9;
const double kDeg = std::numbers::pi / 180.0;

class BarrettKinematics : public ::testing::Test {
 protected:
  HandModel hand = load_hand("barrett");
  std::vector<Pose> X_HandLink = std::vector<Pose>(hand.link_count());
  std::array<Vector3, 3> tips{};

  void pose_at(const std::array<double, 4>& dofs) {
    ASSERT_TRUE(hand.forward_kinematics(dofs, Pose::Identity(), X_HandLink));
    ASSERT_TRUE(hand.fingertip_points(X_HandLink, tips));
  }
};

TEST_F(BarrettKinematics, HasFourDofsEightJointsNineteenVirtualContacts) {
  EXPECT_EQ(hand.dof_count(), 4u);
  EXPECT_EQ(hand.joint_count(), 8u);
  EXPECT_EQ(hand.virtual_contacts().size(), 19u);
  EXPECT_EQ(hand.eigengrasp_count(), 2u);
  EXPECT_EQ(hand.fingertips().size(), 3u);
}

TEST_F(BarrettKinematics, OpenFlatHandMatchesDhTable) {
  pose_at({0, 0, 0, 0});
  // F3: base (0, 0, 84), theta1 = +90 deg so the finger points along +y.
  // Proximal axis at y = A1 = 50, distal axis at y = 50 + 70 = 120; the
  // distal link is bent up by Phi3 = 42 deg in the (y, z) plane:
  // tip = (0, 120 + 50 cos 42, 84 + 50 sin 42) = (0, 157.157, 117.457) mm.
  EXPECT_NEAR(tips[2].x(), 0.0, kTolerance_m);
  EXPECT_NEAR(tips[2].y(), 0.120 + 0.050 * std::cos(42 * kDeg), kTolerance_m);
  EXPECT_NEAR(tips[2].z(), 0.084 + 0.050 * std::sin(42 * kDeg), kTolerance_m);
  EXPECT_NEAR(tips[2].y(), 0.157157, 1e-6);
  EXPECT_NEAR(tips[2].z(), 0.117457, 1e-6);
  // F1 and F2: theta1 = -90 deg, bases at x = -25 / +25, pointing along -y.
  EXPECT_NEAR(tips[0].x(), -0.025, kTolerance_m);
  EXPECT_NEAR(tips[0].y(), -0.157157, 1e-6);
  EXPECT_NEAR(tips[1].x(), 0.025, kTolerance_m);
  EXPECT_NEAR(tips[1].z(), 0.117457, 1e-6);
}

TEST_F(BarrettKinematics, FingerAtNinetyDegreesPointsOutOfThePalm) {
  pose_at({0, 0, 0, std::numbers::pi / 2});
  // F3 proximal link vertical: distal axis at (0, 50, 84 + 70 = 154).
  // Distal angle in the finger plane: 90 + 90/3 + 42 = 162 deg from +y:
  // tip = (0, 50 + 50 cos 162, 154 + 50 sin 162) = (0, 2.447, 169.451) mm.
  EXPECT_NEAR(tips[2].x(), 0.0, kTolerance_m);
  EXPECT_NEAR(tips[2].y(), 0.002447, 1e-6);
  EXPECT_NEAR(tips[2].z(), 0.169451, 1e-6);
  const int distal = hand.link_index("f3_distal");
  ASSERT_GE(distal, 0);
  EXPECT_NEAR(X_HandLink[static_cast<std::size_t>(distal)].translation().z(), 0.154, kTolerance_m);
}

TEST_F(BarrettKinematics, SpreadTurnsFingerOneAndTwoOppositeWays) {
  pose_at({std::numbers::pi / 2, 0, 0, 0});
  // theta1(F1) = -90 - 90 = -180 deg: F1 points along -x from (-25, 0, 84);
  // tip = (-25 - 50 - 70 - 50 cos 42, 0, 84 + 50 sin 42)
  //     = (-182.157, 0, 117.457) mm. F2 mirrors it: theta1 = 0, along +x.
  EXPECT_NEAR(tips[0].x(), -0.182157, 1e-6);
  EXPECT_NEAR(tips[0].y(), 0.0, kTolerance_m);
  EXPECT_NEAR(tips[0].z(), 0.117457, 1e-6);
  EXPECT_NEAR(tips[1].x(), 0.182157, 1e-6);
  EXPECT_NEAR(tips[1].y(), 0.0, kTolerance_m);
  // F3 does not spread.
  EXPECT_NEAR(tips[2].y(), 0.157157, 1e-6);
}

TEST_F(BarrettKinematics, WristPoseIsAppliedToEveryLink) {
  Pose X_ObjectHand = Pose::Identity();
  X_ObjectHand.translation() = Vector3(0.1, -0.2, 0.3);
  X_ObjectHand.linear() = Eigen::AngleAxisd(0.7, Vector3(1, 2, 3).normalized()).toRotationMatrix();
  std::vector<Pose> X_ObjectLink(hand.link_count());
  const std::array<double, 4> dofs = {0.4, 1.0, 0.5, 1.2};
  ASSERT_TRUE(hand.forward_kinematics(dofs, Pose::Identity(), X_HandLink));
  ASSERT_TRUE(hand.forward_kinematics(dofs, X_ObjectHand, X_ObjectLink));
  for (std::size_t i = 0; i < hand.link_count(); ++i) {
    EXPECT_TRUE((X_ObjectHand * X_HandLink[i]).isApprox(X_ObjectLink[i], 1e-12)) << i;
  }
}

TEST_F(BarrettKinematics, DistalFollowsOneThirdBeforeBreakaway) {
  const std::array<double, 4> dofs = {0.3, 1.2, 0.6, 0.9};
  std::array<double, 8> joints{};
  ASSERT_TRUE(hand.dofs_to_joints(dofs, joints));
  EXPECT_DOUBLE_EQ(joints[static_cast<std::size_t>(hand.joint_index("f1_spread"))], 0.3);
  EXPECT_DOUBLE_EQ(joints[static_cast<std::size_t>(hand.joint_index("f2_spread"))], 0.3);
  EXPECT_NEAR(joints[static_cast<std::size_t>(hand.joint_index("f1_distal"))], 0.4, 1e-12);
  EXPECT_NEAR(joints[static_cast<std::size_t>(hand.joint_index("f3_distal"))], 0.3, 1e-12);
}

TEST_F(BarrettKinematics, AfterBreakawayProximalFreezesAndDistalKeepsClosing) {
  // F1 broke away at 0.9 rad; now the DOF is at 1.2 rad.
  const double nan = std::nan("");
  const std::array<double, 4> breakaway_at = {nan, 0.9, nan, nan};
  const std::array<double, 4> dofs = {0.0, 1.2, 1.2, 1.2};
  std::array<double, 8> joints{};
  ASSERT_TRUE(hand.dofs_to_joints(dofs, breakaway_at, joints));
  const auto joint = [&](const char* name) {
    return joints[static_cast<std::size_t>(hand.joint_index(name))];
  };
  EXPECT_NEAR(joint("f1_proximal"), 0.9, 1e-12);
  // Distal: 0.9 / 3 at the break, then 4/3 (125 / 93.75) per unit of DOF:
  // 0.3 + 4/3 * 0.3 = 0.7 rad.
  EXPECT_NEAR(joint("f1_distal"), 0.7, 1e-9);
  EXPECT_NEAR(joint("f2_proximal"), 1.2, 1e-12);
  EXPECT_NEAR(joint("f2_distal"), 0.4, 1e-9);
  // Opening below the breakaway value re-engages the coupling.
  const std::array<double, 4> reopened = {0.0, 0.6, 0.6, 0.6};
  ASSERT_TRUE(hand.dofs_to_joints(reopened, breakaway_at, joints));
  EXPECT_NEAR(joint("f1_proximal"), 0.6, 1e-12);
  EXPECT_NEAR(joint("f1_distal"), 0.2, 1e-9);
}

TEST_F(BarrettKinematics, EigengraspOriginAndDirectionsMatchReference) {
  const auto& set = hand.eigengrasps();
  EXPECT_EQ(set.origin, (std::vector<double>{1.13, 0.79, 0.79, 0.79}));
  EXPECT_EQ(set.eigengrasps[0].direction, (std::vector<double>{1, 0, 0, 0}));
  const double third = 1.0 / std::sqrt(3.0);
  for (std::size_t i = 1; i < 4; ++i) {
    EXPECT_NEAR(set.eigengrasps[1].direction[i], third, 1e-12);
  }
  // a = (0.2, 0.5 sqrt 3) -> spread 1.33, fingers 0.79 + 0.5 = 1.29.
  std::array<double, 4> dofs{};
  const std::array<double, 2> amplitudes = {0.2, 0.5 * std::sqrt(3.0)};
  ASSERT_TRUE(hand.amplitudes_to_dofs(amplitudes, dofs));
  EXPECT_NEAR(dofs[0], 1.33, 1e-12);
  EXPECT_NEAR(dofs[1], 1.29, 1e-12);
  std::array<double, 2> back{};
  ASSERT_TRUE(hand.dofs_to_amplitudes(dofs, back));
  EXPECT_NEAR(back[0], amplitudes[0], 1e-12);
  EXPECT_NEAR(back[1], amplitudes[1], 1e-12);
}

TEST_F(BarrettKinematics, AmplitudesBeyondTheRangeAreClampedToDofLimits) {
  std::array<double, 4> dofs{};
  ASSERT_TRUE(hand.amplitudes_to_dofs(std::array<double, 2>{10.0, 10.0}, dofs));
  EXPECT_DOUBLE_EQ(dofs[0], hand.dofs()[0].upper);
  EXPECT_DOUBLE_EQ(dofs[3], hand.dofs()[3].upper);
  // Derived amplitude range of EG0: spread origin 1.13 in [0, pi].
  EXPECT_NEAR(hand.eigengrasps().eigengrasps[0].min_amplitude, -1.13, 1e-9);
  EXPECT_NEAR(hand.eigengrasps().eigengrasps[0].max_amplitude, std::numbers::pi - 1.13, 1e-9);
}

TEST_F(BarrettKinematics, VirtualContactsFollowTheirLinks) {
  pose_at({0, 0, 0, std::numbers::pi / 2});
  std::vector<SurfacePoint> contacts(hand.virtual_contacts().size());
  ASSERT_TRUE(hand.virtual_contact_points(X_HandLink, contacts));
  // Palm contacts face +z at the palm surface (z = 83.5 mm).
  for (std::size_t i = 0; i < 4; ++i) {
    EXPECT_NEAR(contacts[i].position_m.z(), 0.0835, 1e-12);
    EXPECT_NEAR(contacts[i].normal.z(), 1.0, 1e-12);
  }
  // F3 proximal vertical: its inner face (link +y) faces the palm centre, -y.
  for (std::size_t i = 0; i < contacts.size(); ++i) {
    const auto& vc = hand.virtual_contacts()[i];
    if (hand.links()[static_cast<std::size_t>(vc.link)].name == "f3_proximal") {
      EXPECT_NEAR(contacts[i].normal.y(), -1.0, 1e-12);
      EXPECT_NEAR(contacts[i].position_m.y(), 0.05 - 0.015, 1e-12);
    }
  }
}

TEST_F(BarrettKinematics, WrongSpanSizesAreRefused) {
  std::array<double, 3> too_few{};
  EXPECT_FALSE(hand.forward_kinematics(too_few, Pose::Identity(), X_HandLink));
  std::vector<Pose> too_short(2);
  EXPECT_FALSE(hand.forward_kinematics(std::array<double, 4>{}, Pose::Identity(), too_short));
}

}  // namespace
}  // namespace planner::models
