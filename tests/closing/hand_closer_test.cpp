// Closing checks with the Barrett hand: enveloping a cylinder, breakaway,
// a fingertip grasp on a small box, an object out of reach, and capped work.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "closing_fixture.hpp"
#include "test_support/allocation_counter.hpp"

namespace {

using namespace closing_test;
using planner::closing::ClosingStatus;
using planner::closing::DofStop;
using planner::models::make_box;
using planner::models::make_cylinder;
using planner::models::make_object;

constexpr double kOpen[4] = {0.0, 0.0, 0.0, 0.0};

TEST(HandCloser, BarrettEnvelopsACylinderWithEveryFingerStoppedAtTheSurface) {
  const double radius_m = 0.035;
  ClosingRig rig(make_object("cylinder", make_cylinder(radius_m, 0.15)));
  // Palm face 25 mm from the surface: the approach brings it to contact.
  const Pose X_ObjectHand =
      barrett_facing_minus_x(Vector3(radius_m + 0.025 + kBarrettPalmOffset_m, 0.0, 0.0));
  const auto& result = rig.check->check(X_ObjectHand, kOpen);
  const auto& closing = rig.check->closing();
  ASSERT_EQ(closing.status, ClosingStatus::converged);
  EXPECT_TRUE(closing.palm_touched);
  EXPECT_GT(closing.approach_moved_m, 0.005);
  EXPECT_LE(closing.approach_moved_m, rig.config.closing.approach_max_m);
  EXPECT_EQ(closing.stop[0], DofStop::not_moving);  // the spread stays put
  for (int finger = 1; finger <= 3; ++finger) {
    EXPECT_EQ(closing.stop[static_cast<std::size_t>(finger)], DofStop::contact) << finger;
    EXPECT_GT(closing.dofs[static_cast<std::size_t>(finger)], 0.5) << finger;
  }
  // Every distal link ends at the surface: within 1 mm, penetrating < 0.5 mm.
  for (const char* name : {"f1_distal", "f2_distal", "f3_distal"}) {
    const double gap_m = rig.link_gap_m(rig.link(name));
    EXPECT_LT(gap_m, 0.001) << name;
    EXPECT_GT(gap_m, -0.0005) << name;
  }
  EXPECT_LT(result.max_penetration_m, 0.0005);
  EXPECT_TRUE(result.force_closure);
  EXPECT_GT(result.quality.epsilon, 0.05);
  EXPECT_GE(result.contact_count, 4u);
}

TEST(HandCloser, BreakawayFreezesTheProximalLinkWhileTheDistalKeepsClosing) {
  // A thin cylinder near finger 3's proximal link: that link touches first.
  ClosingRig rig(make_object("thin cylinder", make_cylinder(0.025, 0.15)));
  const Pose X_ObjectHand =
      barrett_facing_minus_x(Vector3(0.025 + 0.02 + kBarrettPalmOffset_m, -0.04, 0.0));
  rig.check->check(X_ObjectHand, kOpen);
  const auto& closing = rig.check->closing();
  ASSERT_EQ(closing.status, ClosingStatus::converged);
  const double broke_at = closing.breakaway_at[3];
  ASSERT_TRUE(std::isfinite(broke_at));
  EXPECT_GT(closing.dofs[3], broke_at + 0.1);  // the DOF kept closing after breakaway
  // The proximal joint holds the breakaway value; the distal went past 1/3.
  std::vector<double> joints(rig.hand.joint_count());
  const std::span<const double> dofs(closing.dofs.data(), rig.hand.dof_count());
  const std::span<const double> breakaway(closing.breakaway_at.data(), rig.hand.dof_count());
  ASSERT_TRUE(rig.hand.dofs_to_joints(dofs, breakaway, joints));
  const auto proximal = static_cast<std::size_t>(rig.hand.joint_index("f3_proximal"));
  const auto distal = static_cast<std::size_t>(rig.hand.joint_index("f3_distal"));
  EXPECT_NEAR(joints[proximal], broke_at, 1e-9);
  EXPECT_GT(joints[distal], closing.dofs[3] / 3.0 + 0.1);
  // Both of finger 3's links touch the object at the end.
  EXPECT_LT(rig.link_gap_m(rig.link("f3_proximal")), 0.001);
  EXPECT_LT(rig.link_gap_m(rig.link("f3_distal")), 0.001);
}

TEST(HandCloser, FingertipGraspOnASmallBoxTouchesWithTheDistalLinksOnly) {
  planner::closing::GraspCheckConfig config;
  config.closing.approach_to_contact = false;
  ClosingRig rig(make_object("small box", make_box(Vector3::Constant(0.03))), config);
  // Fingers half closed, box 7 cm in front of the palm: only fingertips reach.
  const double pregrasp[4] = {0.0, 0.5, 0.5, 0.5};
  const Pose X_ObjectHand =
      barrett_facing_minus_x(Vector3(0.015 + 0.07 + kBarrettPalmOffset_m, 0.0, 0.0));
  const auto& result = rig.check->check(X_ObjectHand, pregrasp);
  ASSERT_EQ(rig.check->closing().status, ClosingStatus::converged);
  ASSERT_GE(result.contact_count, 3u);
  const int distal[3] = {rig.link("f1_distal"), rig.link("f2_distal"), rig.link("f3_distal")};
  for (const auto& contact : rig.check->contacts()) {
    EXPECT_TRUE(contact.link == distal[0] || contact.link == distal[1] || contact.link == distal[2])
        << "contact on link " << contact.link;
    EXPECT_DOUBLE_EQ(contact.friction, 1.0);  // rubber fingertip on plastic
  }
  EXPECT_TRUE(result.force_closure);
  EXPECT_TRUE(result.accepted);
}

TEST(HandCloser, ObjectOutOfReachGivesNoContactsAndNoSolution) {
  ClosingRig rig(make_object("far cylinder", make_cylinder(0.035, 0.15)));
  const Pose X_ObjectHand =
      barrett_facing_minus_x(Vector3(0.035 + 0.30 + kBarrettPalmOffset_m, 0.0, 0.0));
  const auto& result = rig.check->check(X_ObjectHand, kOpen);
  const auto& closing = rig.check->closing();
  EXPECT_EQ(closing.status, ClosingStatus::converged);
  EXPECT_FALSE(closing.palm_touched);
  EXPECT_EQ(closing.approach_moved_m, 0.0);  // nothing touched: the approach was undone
  EXPECT_EQ(result.contact_count, 0u);
  EXPECT_FALSE(result.force_closure);
  EXPECT_FALSE(result.accepted);
  for (int finger = 1; finger <= 3; ++finger) {
    // Each finger ran to its limit or into another finger, never the object.
    EXPECT_NE(closing.stop[static_cast<std::size_t>(finger)], DofStop::unfinished);
  }
}

TEST(HandCloser, StepCapStopsTheClosingAndSaysSo) {
  planner::closing::GraspCheckConfig config;
  config.closing.max_steps = 5;
  ClosingRig rig(make_object("cylinder", make_cylinder(0.035, 0.15)), config);
  const Pose X_ObjectHand =
      barrett_facing_minus_x(Vector3(0.035 + 0.025 + kBarrettPalmOffset_m, 0.0, 0.0));
  const auto& result = rig.check->check(X_ObjectHand, kOpen);
  EXPECT_EQ(rig.check->closing().status, ClosingStatus::step_cap_reached);
  EXPECT_LE(rig.check->closing().steps, 6u);
  EXPECT_FALSE(result.accepted);
}

TEST(HandCloser, PreGraspInCollisionIsReportedInvalid) {
  ClosingRig rig(make_object("cylinder", make_cylinder(0.035, 0.15)));
  const Pose X_ObjectHand = barrett_facing_minus_x(Vector3(0.05, 0.0, 0.0));  // palm inside
  const auto& result = rig.check->check(X_ObjectHand, kOpen);
  EXPECT_EQ(rig.check->closing().status, ClosingStatus::invalid_start);
  EXPECT_FALSE(result.accepted);
}

TEST(HandCloser, AHandWhollyInsideTheObjectIsAnInvalidStartThoughNoTriangleTouchesIt) {
  // A 1 m box swallows the whole open hand: no link shape meets a triangle,
  // so ODE reports nothing; the closer's start check must still refuse it.
  // 20 mm field cells: a 3 mm grid over a metre is 50 M nodes (minutes
  // under qemu).
  ClosingRig rig(make_object("big box", make_box(Vector3(1.0, 1.0, 1.0))), {}, 0.02);
  const Pose X_ObjectHand = barrett_facing_minus_x(Vector3(0.1, 0.0, 0.0));
  std::vector<Pose> X_ObjectLink(rig.hand.link_count());
  ASSERT_TRUE(rig.hand.forward_kinematics(kOpen, X_ObjectHand, X_ObjectLink));
  ASSERT_FALSE(rig.check->world().hand_collides(X_ObjectLink)) << "premise: ODE sees nothing";
  const auto& result = rig.check->check(X_ObjectHand, kOpen);
  EXPECT_EQ(rig.check->closing().status, ClosingStatus::invalid_start);
  EXPECT_FALSE(result.accepted);
}

TEST(HandCloser, CheckAllocatesNothingAfterConstruction) {
  ClosingRig rig(make_object("cylinder", make_cylinder(0.035, 0.15)));
  const Pose X_ObjectHand =
      barrett_facing_minus_x(Vector3(0.035 + 0.025 + kBarrettPalmOffset_m, 0.0, 0.0));
  rig.check->check(X_ObjectHand, kOpen);  // warm-up
  test_support::AllocationScope scope;
  for (int i = 0; i < 5; ++i) {
    rig.check->check(X_ObjectHand, kOpen);
  }
  EXPECT_EQ(scope.allocations(), 0u);
}

TEST(HandCloser, SameInputGivesTheSameResult) {
  ClosingRig rig(make_object("cylinder", make_cylinder(0.035, 0.15)));
  const Pose X_ObjectHand =
      barrett_facing_minus_x(Vector3(0.035 + 0.025 + kBarrettPalmOffset_m, 0.01, 0.02));
  const auto first = rig.check->check(X_ObjectHand, kOpen);
  const auto first_dofs = rig.check->closing().dofs;
  const auto second = rig.check->check(X_ObjectHand, kOpen);
  EXPECT_EQ(first_dofs, rig.check->closing().dofs);
  EXPECT_EQ(first.quality.epsilon, second.quality.epsilon);
}

}  // namespace
