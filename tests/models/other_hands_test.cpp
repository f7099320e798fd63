// The human, DLR II and Robonaut hands: they load with the paper's DOF
// counts, their eigengrasps are valid, FK matches hand-computed poses, and
// the open hand and the eigengrasp origin posture do not self-collide.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "planner/models/collision_world.hpp"
#include "planner/models/hand_loader.hpp"
#include "planner/models/object_set.hpp"
#include "planner/models/ode_thread.hpp"

namespace planner::models {
namespace {

TEST(OtherHands, DofCountsMatchThePaper) {
  EXPECT_EQ(load_hand("human").dof_count(), 20u);
  EXPECT_EQ(load_hand("dlr").dof_count(), 12u);
  EXPECT_EQ(load_hand("robonaut").dof_count(), 14u);
  for (const char* name : {"human", "dlr", "robonaut"}) {
    EXPECT_EQ(load_hand(name).eigengrasp_count(), 2u) << name;
  }
}

TEST(OtherHands, HumanEigengraspsAreTheSantelloVectorsNormalised) {
  const HandModel hand = load_hand("human");
  const std::vector<double> eg0 = {-1, 1,   .3, .15, 0, 1,  0,  0, 1,  1,
                                   .5, .15, 1,  1,   1, .3, -1, 1, .1, .1};
  double norm = 0.0;
  for (double v : eg0) {
    norm += v * v;
  }
  norm = std::sqrt(norm);
  for (std::size_t i = 0; i < 20; ++i) {
    EXPECT_NEAR(hand.eigengrasps().eigengrasps[0].direction[i], eg0[i] / norm, 1e-12) << i;
  }
  EXPECT_NEAR(hand.eigengrasps().origin[1], 0.7429, 1e-12);
  EXPECT_NEAR(hand.eigengrasps().origin[17], -0.789654, 1e-12);
}

TEST(OtherHands, HumanIndexFingerForwardKinematics) {
  const HandModel hand = load_hand("human");
  std::vector<Pose> X_HandLink(hand.link_count());
  std::vector<Vector3> tips(hand.fingertips().size());
  std::vector<double> dofs(20, 0.0);
  // Straight: MCP at (31, 90, 0) mm, phalanges 40 + 23 + 18 mm along +y.
  ASSERT_TRUE(hand.forward_kinematics(dofs, Pose::Identity(), X_HandLink));
  ASSERT_TRUE(hand.fingertip_points(X_HandLink, tips));
  EXPECT_TRUE(tips[0].isApprox(Vector3(0.031, 0.171, 0.0), 1e-9)) << tips[0].transpose();
  // MCP 90 deg: the finger points out of the palm (+z): (31, 90, 81) mm.
  dofs[static_cast<std::size_t>(hand.dof_index("index_j1"))] = std::numbers::pi / 2;
  ASSERT_TRUE(hand.forward_kinematics(dofs, Pose::Identity(), X_HandLink));
  ASSERT_TRUE(hand.fingertip_points(X_HandLink, tips));
  EXPECT_NEAR((tips[0] - Vector3(0.031, 0.09, 0.081)).norm(), 0.0, 1e-9) << tips[0].transpose();
  // And PIP 90 deg: the middle and distal phalanges point back (-y):
  // (31, 90 - 23 - 18, 40) = (31, 49, 40) mm.
  dofs[static_cast<std::size_t>(hand.dof_index("index_j2"))] = std::numbers::pi / 2;
  ASSERT_TRUE(hand.forward_kinematics(dofs, Pose::Identity(), X_HandLink));
  ASSERT_TRUE(hand.fingertip_points(X_HandLink, tips));
  EXPECT_NEAR((tips[0] - Vector3(0.031, 0.049, 0.040)).norm(), 0.0, 1e-9) << tips[0].transpose();
}

TEST(OtherHands, DlrDistalJointFollowsThePip) {
  const HandModel hand = load_hand("dlr");
  std::vector<double> dofs(12, 0.0);
  dofs[static_cast<std::size_t>(hand.dof_index("f2_pip"))] = 0.7;
  std::vector<double> joints(hand.joint_count());
  ASSERT_TRUE(hand.dofs_to_joints(dofs, joints));
  EXPECT_DOUBLE_EQ(joints[static_cast<std::size_t>(hand.joint_index("f2_j3"))], 0.7);
  // Proximal 55 mm, then middle 30 + distal 25 mm turned 0.7 rad toward +z.
  std::vector<Pose> X_HandLink(hand.link_count());
  std::vector<Vector3> tips(hand.fingertips().size());
  ASSERT_TRUE(hand.forward_kinematics(dofs, Pose::Identity(), X_HandLink));
  ASSERT_TRUE(hand.fingertip_points(X_HandLink, tips));
  const Vector3 expected(0.0, 0.11 + 0.055 + 0.030 * std::cos(0.7) + 0.025 * std::cos(1.4),
                         0.030 * std::sin(0.7) + 0.025 * std::sin(1.4));
  EXPECT_NEAR((tips[1] - expected).norm(), 0.0, 1e-9) << tips[1].transpose();
}

TEST(OtherHands, OpenAndOriginPosturesDoNotSelfCollide) {
  OdeThreadScope ode;
  const ObjectModel sphere = make_builtin_object("sphere");
  for (const std::string& name : builtin_hand_names()) {
    const HandModel hand = load_hand(name);
    CollisionWorldOptions options;
    options.include_obstacles = false;
    CollisionWorld world(hand, sphere, options);
    Pose far = Pose::Identity();
    far.translation() = Vector3(1.0, 1.0, 1.0);
    std::vector<Pose> X_ObjectLink(hand.link_count());
    std::vector<double> dofs(hand.dof_count(), 0.0);
    hand.clamp_dofs(dofs);
    ASSERT_TRUE(hand.forward_kinematics(dofs, far, X_ObjectLink));
    EXPECT_FALSE(world.hand_collides(X_ObjectLink)) << name << " open";
    ASSERT_TRUE(hand.forward_kinematics(hand.eigengrasps().origin, far, X_ObjectLink));
    EXPECT_FALSE(world.hand_collides(X_ObjectLink)) << name << " eigengrasp origin";
  }
}

}  // namespace
}  // namespace planner::models
