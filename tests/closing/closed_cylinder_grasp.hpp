// A Barrett grasp closed on a cylinder (closing_fixture's side approach),
// kept with its closed DOFs and breakaway values for the lift tests.
#pragma once

#include <vector>

#include "closing_fixture.hpp"
#include "planner/closing/lift_test.hpp"

namespace closing_test {

inline constexpr double kLiftCylinderRadius_m = 0.035;

struct ClosedCylinderGrasp {
  // A cylinder of length_m along the hand's x, the palm face palm_gap_m from
  // its surface, fingers open; approach_to_contact as the closer's option.
  ClosedCylinderGrasp(double length_m, double palm_gap_m, bool approach_to_contact)
      : rig(planner::models::make_object(
                "cylinder", planner::models::make_cylinder(kLiftCylinderRadius_m, length_m)),
            check_config(approach_to_contact)) {
    constexpr double kOpen[4] = {0.0, 0.0, 0.0, 0.0};
    rig.check->check(barrett_facing_minus_x(
                         Vector3(kLiftCylinderRadius_m + palm_gap_m + kBarrettPalmOffset_m, 0, 0)),
                     kOpen);
    const auto& closing = rig.check->closing();
    X_ObjectHand = closing.X_ObjectHand;
    dofs.assign(closing.dofs.begin(), closing.dofs.begin() + closing.dof_count);
    breakaway_at.assign(closing.breakaway_at.begin(),
                        closing.breakaway_at.begin() + closing.dof_count);
  }

  static planner::closing::GraspCheckConfig check_config(bool approach_to_contact) {
    planner::closing::GraspCheckConfig config;
    config.closing.approach_to_contact = approach_to_contact;
    // The one-fingertip disk closing needs about 410 steps, most of them
    // minimum steps next to the disk: the default cap of 400 would stop it.
    config.closing.max_steps = 500;
    return config;
  }

  planner::closing::LiftTestResult lift(const planner::closing::LiftTestConfig& config = {}) const {
    return lift_with(rig.hand, config);
  }
  // The same grasp lifted by another model of the hand (another finger drive).
  planner::closing::LiftTestResult lift_with(const planner::models::HandModel& hand,
                                             const planner::closing::LiftTestConfig& config) const {
    planner::closing::LiftTest test(hand, rig.object, config);
    return test.run(X_ObjectHand, dofs, breakaway_at);
  }

  ClosingRig rig;
  Pose X_ObjectHand = Pose::Identity();
  std::vector<double> dofs;
  std::vector<double> breakaway_at;
};

// The enveloping grasp of hand_closer_test: palm 25 mm from a 35 mm
// cylinder, approach to contact, every finger closed onto the surface.
struct EnvelopingGrasp : ClosedCylinderGrasp {
  EnvelopingGrasp() : ClosedCylinderGrasp(0.15, 0.025, true) {}
};

}  // namespace closing_test
