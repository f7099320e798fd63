// The physics lift test (state-of-the-art.md §1, DESIGN.md §7): with ODE
// dynamics, hold the hand fixed at the grasp, drive the closed fingers with
// the hand's own drive, give the object its mass and apply gravity along
// +-x, +-y, +-z (object frame) in turn. The grasp holds if, in every
// direction, the object stays within max_displacement_m (10 mm) and
// max_rotation_rad (15 deg), and the closed grasp starts with no
// penetration beyond a limit.
//
// What one direction simulates (fresh world each time, from the closed
// posture): settle_s (0.1 s) of squeeze without gravity, the fingers closing
// under their torque onto the object (the object's motion in it counts
// against the same limits, from the planned pose; simulated once, in the
// first direction, and its end state copied into the others); then gravity,
// for up to duration_per_direction_s (1 s), the object's motion measured
// from where the squeeze left it. With stop_when_decided (the default) the gravity phase
// ends early once the verdict is known (see that field), and the first
// direction that fails ends the test.
//
// Drive model, from the hand description (models::FingerDrive): every joint
// a DOF closes is a velocity motor at the DOF's closing speed whose torque
// is capped at the joint's closing torque (hand.joint_closing_torque_nm:
// Barrett 0.5 N m, the others their URDF effort limits); self-locking
// drives (the Barrett's worm gears) cannot be pushed back open, backdrivable
// ones (human, DLR, Robonaut) give way to a load above that torque; these
// are servos to a target just past the closed posture (the squeeze), not
// motors closing without end (LiftTestConfig::backdrivable_squeeze_rad). A joint
// frozen by breakaway is locked. Palm-side links are static geoms; finger
// links are rigid bodies that feel no gravity (the hand holds itself).
// Object mass: its mesh volume times its density (ObjectModel). Friction per
// contact from the material pair, as in the closing check. Deterministic:
// fixed steps, and ODE's one global random generator (QuickStep's constraint
// order) reseeded per direction and saved and restored around every step,
// which runs under models::ode_global_mutex(), so lift tests on several
// threads neither race nor change each other's results. Call on a thread
// inside a models::OdeThreadScope.
//
// Memory: the ODE world (object body and trimesh, one body, hinge and geoms
// per link that can move) is built once in the constructor and re-posed by
// every run(), so a run allocates nothing once ODE's step arena and contact
// pool have grown to the largest contact set met (the planner's hold check,
// planner/online, runs it on a tester thread after arming; DESIGN.md §5).
// A link a run does not drive (its joint locked by breakaway, or no DOF
// moves it) is a disabled body with its hinge detached: what touches it
// meets the static world, as a static geom would.
#pragma once

#include <array>
#include <memory>
#include <optional>
#include <span>

#include "planner/closing/grasp_contacts.hpp"
#include "planner/core/pose.hpp"
#include "planner/models/hand_model.hpp"
#include "planner/models/object_model.hpp"

namespace planner::closing {

struct LiftTestConfig {
  // Unset: the object's own density (ObjectModel::density_kg_per_m3); the
  // mass is the density times the mesh volume either way.
  std::optional<double> object_density_kg_per_m3;
  double gravity_m_per_s2 = 9.81;
  double duration_per_direction_s = 1.0;
  // Squeeze before gravity: the fingers close under their torque with no
  // gravity, as a real hand's grip builds up before the lift.
  double settle_s = 0.1;
  double time_step_s = 0.001;
  // Unset: each joint's closing torque from the hand description
  // (HandModel::joint_closing_torque_nm); set: this torque on every driven
  // joint (lift_diagnostic's sweeps).
  std::optional<double> joint_torque_nm;
  // How the torque is applied. true: as the Barrett closes, a velocity
  // motor (the DOF's closing speed from the hand model) whose torque is
  // capped at joint_torque_nm, so a blocked finger presses with exactly that
  // torque. false: an explicit constant torque. (Both leave the finger
  // hinges chattering at 0.3-2 rad/s after 1 s; the rest stop below
  // therefore looks at the object only.)
  bool velocity_motor = true;
  // Backdrivable fingers (velocity_motor only) are torque-capped position
  // servos, as the simulated motors leave them: each joint is driven toward
  // its closed angle plus backdrivable_squeeze_rad in its closing direction,
  // at backdrivable_servo_gain_per_s times the angle still to go (capped at
  // the closing speed), with at most its closing torque. A finger blocked by
  // the object presses with that torque; one that reached its target holds
  // there with up to that torque and gives way above it. Without the target
  // (squeeze unset) every joint closed at full speed and torque for the
  // whole test, so the side with more fingers (every fingertip is 20-30 N by
  // make_hands.py) pushed the thumb open and shoved the object along at the
  // closing speed. Measured (grasp-tool plan --hand human --object cylinder
  // --deterministic --work 20 --lift-test): from above (0,0,1) the squeeze
  // moved the object 6.6-10 mm without the target, 3.4-5.2 mm with it (none
  // of 10 holds either way: fingertip grasps, lateral gravity); from the
  // side (1,0,0) 3 of 4 held at up to 9.1 mm without, 4 of 4 at up to
  // 2.1 mm and 2.8 deg with it. (The Barrett's self-locking drive is
  // unchanged.) 0.05 rad: about 4 mm at an 8 cm fingertip, under half the
  // 10 mm limit; not tuned (no sweep of it has been run yet).
  std::optional<double> backdrivable_squeeze_rad = 0.05;
  double backdrivable_servo_gain_per_s = 20.0;
  double finger_link_mass_kg = 0.05;
  // A numerical choice, not a hand fact: a link is at least this heavy per
  // N m of its joint's closing torque (Barrett 0.5 N m: 0.05 kg, unchanged;
  // human MCP 1.6 N m: 0.16 kg; DLR MCP 3.3 N m: 0.33 kg). Finger links feel
  // no gravity, so their mass only sets how stiff the motor-link-contact
  // system is: with 50 g links, 1 ms steps let 1.6-3.3 N m motors knock
  // objects loose (lift_diagnostic --hand human: 2 of 44 held at 1 ms, 11 at
  // 0.25 ms, 10 with 0.2 kg links at 1 ms).
  double finger_link_mass_per_torque_kg_per_nm = 0.1;
  // Unset: from the hand description (FingerDrive::Type::self_locking: a
  // finger can close further under its torque but the object cannot push it
  // back open; backdrivable: free hinges under the capped motor).
  std::optional<bool> self_locking_fingers;
  // Contact and joint softness (ODE ERP/CFM) and QuickStep iterations.
  // Iterations: a convergence study with lift_diagnostic (36 force-closure
  // grasps, 1 ms steps, before the surface layer and the object-only rest
  // stop below) held 22 / 26 / 28 of them at 30 / 100 / 200 iterations and
  // 12 / 15 / 15 of the 17 with epsilon > 0.05: at 30 the unconverged
  // solver lets grasps creep loose, an artefact. 100 is the cheapest
  // converged count for accepted grasps (then ~0.5 s CPU per grasp against
  // ~0.2 s at 30; ~0.13-0.27 s with the layer and the rest stop). With the
  // layer, 50 iterations still lost 3 of 42 holds net. ODE's exact
  // dWorldStep is no alternative: its LCP fails ("s <= 0") on these
  // contact sets.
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
  // ODE's contact surface layer: contacts may sink this deep before ERP
  // pushes them apart. With none (ODE's default) every contact is pushed
  // out each step and made again the next: the object vibrated at a median
  // 8 mm/s (1 mm/s with 0.3 mm) and crept by a time-step artefact, so 1 ms
  // steps dropped grasps that hold at 0.5 ms. lift_diagnostic (66 grasps, 24
  // candidates per object) against a 0.5 ms, 0.3 mm reference holding 52:
  // no layer held 45 (8 reference holds lost, 1 gained), 0.3 mm holds 50
  // (2 lost, none gained); of the 31 above epsilon 0.05 the reference and
  // 0.3 mm hold 28, no layer 25 (no layer at 0.5 ms: 50 and 27, still
  // converging). 0.3 mm is under a third of the 1 mm penetration limit.
  double contact_surface_layer_m = 3e-4;
  double joint_erp = 0.2;
  double joint_cfm = 1e-6;
  int solver_iterations = 100;
  double max_displacement_m = 0.010;
  double max_rotation_rad = 0.2617993877991494;  // 15 degrees
  double max_initial_penetration_m = 0.001;
  // Stop as soon as the verdict is known (gravity phase only; the squeeze
  // always runs its settle_s): a direction fails the moment the
  // object has moved beyond a limit (motion is the worst over the run, not
  // only at its end), the grasp when one direction failed (later ones are
  // not run), and a direction holds once the object has stayed within
  // rest_drift_m and rest_drift_rad of one pose for rest_window_s with its
  // worst motion under rest_limit_fraction of the limits: drifting on at
  // the window's bound (2 mm/s, 2 deg/s) for the rest of the second would
  // add under 2 mm and 2 deg to a motion under half the limits. (A speed
  // test does not work: the object vibrates at mm/s about a fixed pose.)
  // On the 66 grasps it gives the full run's verdict on every one, at 1.49 s
  // instead of 6 s simulated per grasp (about 0.23 s CPU per grasp against
  // 0.63 s with the old speed test, which never fired); looser windows
  // (0.5 mm, or 0.05 s) turned 2-3 of 42 failures into holds. (Those
  // figures are from the 2 cm limit; with 10 mm the window asks for motion
  // under 5 mm.) false: simulate every direction for the whole duration.
  bool stop_when_decided = true;
  double rest_window_s = 0.1;
  double rest_drift_m = 2e-4;
  double rest_drift_rad = 3.490658503988659e-3;  // 0.2 degrees
  double rest_limit_fraction = 0.5;
  ContactModelConfig contacts;
};

struct LiftTestResult {
  bool held = false;
  // Worst over the directions run, each the larger of the squeeze's motion
  // (from the planned pose) and the gravity phase's (from the squeezed pose).
  double max_displacement_m = 0.0;
  double max_rotation_rad = 0.0;
  double object_mass_kg = 0.0;  // density x mesh volume
  bool self_locking = false;    // the drive model used
  // The squeeze's motion of the object (the same in every direction).
  double settle_displacement_m = 0.0;
  double settle_rotation_rad = 0.0;
  double initial_penetration_m = 0.0;
  std::array<bool, 6> held_per_direction{};  // +x, -x, +y, -y, +z, -z
  std::size_t directions_run = 0;            // fewer than 6 after an early failure
  double simulated_s = 0.0;  // simulated time: the squeeze once, then every direction run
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
  // Builds the ODE world (allocates). Call inside a models::OdeThreadScope;
  // hand and object must outlive the test.
  LiftTest(const models::HandModel& hand, const models::ObjectModel& object,
           const LiftTestConfig& config);
  ~LiftTest();
  LiftTest(const LiftTest&) = delete;
  LiftTest& operator=(const LiftTest&) = delete;

  double object_mass_kg() const noexcept { return object_mass_kg_; }
  bool self_locking() const noexcept { return self_locking_; }

  // X_ObjectHand and the closed DOFs (with the breakaway values) of a grasp.
  // One run at a time per LiftTest (one per thread).
  // \note allocation-free after warm-up (see above)
  LiftTestResult run(const Pose& X_ObjectHand, std::span<const double> closed_dofs,
                     std::span<const double> breakaway_at) noexcept;

 private:
  struct World;
  const models::HandModel& hand_;
  LiftTestConfig config_;
  GraspContactModel contact_model_;
  double object_mass_kg_ = 0.0;
  bool self_locking_ = false;
  std::unique_ptr<World> world_;
};

}  // namespace planner::closing
