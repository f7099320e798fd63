// Motor and joint kinematics behind one Barrett puck: motor position and
// velocity in encoder counts with velocity and acceleration limits, the
// finger's inner link / fingertip coupling and the TorqueSwitch breakaway
// (devices.md §B). Pure computation, allocation-free.
#pragma once

#include <cstddef>
#include <numbers>

namespace sim {

namespace barrett_units {
constexpr double kCountsPerMotorRevolution = 4096.0;  // CTS
constexpr double kFingerInnerRatio = 125.0;
constexpr double kFingertipRatioAfterBreakaway = 93.75;  // measured against the palm
constexpr double kSpreadRatio = 17.5;
constexpr double kJointEncoderRatio = 50.0;      // JP counts = 4096 per inner-link rev / 50
constexpr double kFingerRangeCounts = 199111.0;  // 140 degrees of the inner link
constexpr double kSpreadRangeCounts = 35840.0;   // 180 degrees
constexpr double kFingertipMaxRad = 48.0 * std::numbers::pi / 180.0;
constexpr double kRadPerMotorCount = 2.0 * std::numbers::pi / kCountsPerMotorRevolution;
}  // namespace barrett_units

struct FingerLinkAngles {
  double inner_rad = 0.0;      // 0 = open
  double fingertip_rad = 0.0;  // relative to the inner link
};

// What the hand/object physics reports about one finger at its current angles.
struct FingerContact {
  bool inner_link_held = false;      // contact torque on the inner link passes the TorqueSwitch
  bool fingertip_held = false;       // the fingertip cannot close further: the motor stalls
  double fingertip_torque_nm = 0.0;  // read back through the strain gauge
};

// The hook the physics implements. Called once per dynamics substep per
// finger on the stepping thread; must not allocate or block.
class FingerContactHook {
 public:
  virtual ~FingerContactHook() = default;
  virtual FingerContact finger_contact(std::size_t finger_index,
                                       const FingerLinkAngles& angles) noexcept = 0;
};

class PuckJointModel {
 public:
  // motor_counts: true motor position measured from the open stop.
  PuckJointModel(bool is_finger, double motor_counts) noexcept;

  // Accelerates toward the velocity (counts/s), at most max_accel counts/s².
  void drive_velocity(double velocity_counts_per_s, double max_accel_counts_per_s2, double dt_s,
                      const FingerContact& contact) noexcept;

  // Moves toward the target with a trapezoidal profile. Returns true on arrival
  // (position snapped to the target, velocity zero).
  bool drive_to(double target_counts, double max_velocity_counts_per_s,
                double max_accel_counts_per_s2, double dt_s, const FingerContact& contact) noexcept;

  void stop() noexcept { velocity_counts_per_s_ = 0.0; }

  double motor_counts() const noexcept { return motor_counts_; }
  double velocity_counts_per_s() const noexcept { return velocity_counts_per_s_; }
  bool broken_away() const noexcept { return broken_away_; }
  double range_counts() const noexcept;
  // Secondary (joint) encoder on the BH8-282: follows the inner link only.
  double joint_encoder_counts() const noexcept;
  FingerLinkAngles finger_angles() const noexcept;
  double spread_angle_rad() const noexcept;

 private:
  void integrate(double desired_velocity, double max_accel, double dt_s,
                 const FingerContact& contact) noexcept;

  bool is_finger_;
  double motor_counts_;
  double velocity_counts_per_s_ = 0.0;
  bool broken_away_ = false;
  double inner_link_motor_counts_;  // motor position the inner link corresponds to
};

}  // namespace sim
