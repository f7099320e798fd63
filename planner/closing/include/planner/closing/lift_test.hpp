// The physics lift test (state-of-the-art.md §1): with ODE dynamics, hold the
// hand fixed at the grasp, drive the closed fingers with joint torques, give
// the object a mass and apply gravity along +-x, +-y, +-z (object frame) in
// turn, each for a fixed time from the closed grasp. The grasp holds if the
// object moves less than a distance and an angle in every direction and the
// closed grasp starts with no penetration beyond a limit.
//
// Model: palm-side links are static geoms; every other link is a rigid body
// hinged to its parent with its joint's axis, pushed closed by a constant
// torque (a joint frozen by breakaway is locked instead); finger bodies feel
// no gravity (the hand holds itself). Friction per contact from the material
// pair, as in the closing check. Deterministic: fixed steps, fresh world per
// direction. Call on a thread inside a models::OdeThreadScope.
#pragma once

#include <array>
#include <span>

#include "planner/closing/grasp_contacts.hpp"
#include "planner/core/pose.hpp"
#include "planner/models/hand_model.hpp"
#include "planner/models/object_model.hpp"

namespace planner::closing {

struct LiftTestConfig {
  double object_mass_kg = 0.100;
  double gravity_m_per_s2 = 9.81;
  double duration_per_direction_s = 1.0;
  double time_step_s = 0.001;
  // Constant closing torque on every driven finger joint. An assumption:
  // of the order of a Barrett finger's stall torque at the proximal joint.
  double joint_torque_nm = 0.3;
  double finger_link_mass_kg = 0.05;
  double max_displacement_m = 0.02;
  double max_rotation_rad = 0.2617993877991494;  // 15 degrees
  double max_initial_penetration_m = 0.001;
  ContactModelConfig contacts;
};

struct LiftTestResult {
  bool held = false;
  double max_displacement_m = 0.0;  // worst over the six directions
  double max_rotation_rad = 0.0;
  double initial_penetration_m = 0.0;
  std::array<bool, 6> held_per_direction{};  // +x, -x, +y, -y, +z, -z
};

class LiftTest {
 public:
  LiftTest(const models::HandModel& hand, const models::ObjectModel& object,
           const LiftTestConfig& config);

  // X_ObjectHand and the closed DOFs (with the breakaway values) of a grasp.
  LiftTestResult run(const Pose& X_ObjectHand, std::span<const double> closed_dofs,
                     std::span<const double> breakaway_at) const;

 private:
  const models::HandModel& hand_;
  const models::ObjectModel& object_;
  LiftTestConfig config_;
  GraspContactModel contact_model_;
};

}  // namespace planner::closing
