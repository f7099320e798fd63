// The physics lift test (state-of-the-art.md §1): with ODE dynamics, hold the
// hand fixed at the grasp, drive the closed fingers with joint torques, give
// the object a mass and apply gravity along +-x, +-y, +-z (object frame) in
// turn, each for a fixed time from the closed grasp. The grasp holds if the
// object moves less than a distance and an angle in every direction and the
// closed grasp starts with no penetration beyond a limit.
//
// Model: palm-side links are static geoms; every other link is a rigid body
// hinged to its parent with its joint's axis, pushed closed by a constant
// torque and, by default, unable to open (self-locking worm drive); a joint
// frozen by breakaway is locked instead; finger bodies feel no gravity (the
// hand holds itself). Friction per contact from the material
// pair, as in the closing check. Deterministic: fixed steps, fresh world and
// reseeded ODE random generator per direction (so one lift test at a time
// per process). Call on a thread inside a models::OdeThreadScope.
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
  // Constant closing torque on every driven finger joint, from the Barrett
  // facts (devices.md): a proximal link cannot press harder than the
  // TorqueSwitch breakaway torque (0.5; above it the proximal gear
  // free-wheels and only the fingertip keeps closing), and 0.5 N m at the
  // fingertip joint is inside the strain gauge's +-1 N m range and below the
  // 1.14 N m at which the firmware relieves the load, so the real finger
  // sustains it. (The earlier 0.3 was a guess.)
  double joint_torque_nm = 0.5;
  // How the torque is applied. true: as the Barrett closes, a velocity
  // motor (the DOF's closing speed from the hand model) whose torque is
  // capped at joint_torque_nm, so a blocked finger presses with exactly that
  // torque. false: an explicit constant torque. (Both leave the contacts
  // chattering at 1 ms steps, hinge rates of 0.3-2 rad/s after 1 s, so the
  // rest stop below rarely fires; see lift_diagnostic.)
  bool velocity_motor = true;
  double finger_link_mass_kg = 0.05;
  // The finger joints are driven through worm gears (devices.md §B) and the
  // finger pucks run with HOLD = 0, yet a closed Barrett holds its object:
  // the worm drive is self-locking, so a finger can close further under its
  // torque but the object cannot push it back open. false: free hinges
  // (backdrivable), the model before issue 6.
  bool self_locking_fingers = true;
  // Contact and joint softness (ODE ERP/CFM) and QuickStep iterations.
  // Iterations: a convergence study with lift_diagnostic (36 force-closure
  // grasps, 1 ms steps) held 22 / 26 / 28 of them at 30 / 100 / 200
  // iterations and 12 / 15 / 15 of the 17 with epsilon > 0.05: at 30 the
  // unconverged solver lets grasps creep loose, an artefact. 100 is the
  // cheapest converged count for accepted grasps (~0.5 s CPU per grasp
  // against ~0.2 s at 30). ODE's exact dWorldStep is no alternative: its
  // LCP fails ("s <= 0") on these contact sets.
  double contact_erp = 0.2;
  double contact_cfm = 1e-5;
  // Spin (torsional) friction at contacts the hand marks soft, matching the
  // soft-finger quality model (lift_contact_surface.hpp); false: plain
  // Coulomb point contacts everywhere. Measured on the lift diagnostic's 42
  // force-closure grasps (`lift_diagnostic 10 ... 100 0|1`): held 30 -> 31 of
  // 42, 16 -> 17 of 19 above epsilon 0.05; the torque bound (about 1 mm x
  // the normal force) is small, so the effect is at the noise level: it is
  // kept for consistency with the quality model, not for the figure.
  bool soft_contact_spin_friction = true;
  double joint_erp = 0.2;
  double joint_cfm = 1e-6;
  int solver_iterations = 100;
  double max_displacement_m = 0.02;
  double max_rotation_rad = 0.2617993877991494;  // 15 degrees
  double max_initial_penetration_m = 0.001;
  // Stop as soon as the verdict is known: a direction fails the moment the
  // object has moved beyond a limit (motion is the worst over the run, not
  // only at its end), the grasp when one direction failed (later ones are
  // not run), and a direction holds once object and fingers have been at
  // rest (below these speeds) for rest_time_s. false: always simulate every
  // direction for the whole duration (diagnostics).
  bool stop_when_decided = true;
  double rest_speed_m_per_s = 1e-3;
  double rest_angular_speed_rad_per_s = 1e-2;
  double rest_time_s = 0.1;
  ContactModelConfig contacts;
};

struct LiftTestResult {
  bool held = false;
  double max_displacement_m = 0.0;  // worst over the directions run
  double max_rotation_rad = 0.0;
  double initial_penetration_m = 0.0;
  std::array<bool, 6> held_per_direction{};  // +x, -x, +y, -y, +z, -z
  std::size_t directions_run = 0;            // fewer than 6 after an early failure
  double simulated_s = 0.0;                  // simulated time over all directions
  // What each direction did, for diagnosing failures (same order).
  std::array<double, 6> displacement_per_direction_m{};
  std::array<double, 6> rotation_per_direction_rad{};
  // Hand links touching the object at the start (ODE contacts of the closed
  // posture) and how many distinct fingers they belong to.
  std::size_t initial_contact_links = 0;
  std::size_t initial_contact_fingers = 0;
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
