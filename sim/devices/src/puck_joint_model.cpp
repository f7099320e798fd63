// Motor dynamics and finger coupling of one puck; see the header.
#include "sim/puck_joint_model.hpp"

#include <algorithm>
#include <cmath>

namespace sim {

using namespace barrett_units;

PuckJointModel::PuckJointModel(bool is_finger, double motor_counts) noexcept
    : is_finger_(is_finger), motor_counts_(motor_counts), inner_link_motor_counts_(motor_counts) {}

double PuckJointModel::range_counts() const noexcept {
  return is_finger_ ? kFingerRangeCounts : kSpreadRangeCounts;
}

void PuckJointModel::integrate(double desired_velocity, double max_accel, double dt_s,
                               const FingerContact& contact) noexcept {
  const double max_change = max_accel * dt_s;
  velocity_counts_per_s_ +=
      std::clamp(desired_velocity - velocity_counts_per_s_, -max_change, max_change);
  if (is_finger_ && velocity_counts_per_s_ > 0.0) {
    if (contact.fingertip_held) {
      velocity_counts_per_s_ = 0.0;  // the whole train stalls
    } else if (contact.inner_link_held && !broken_away_) {
      // TorqueSwitch: the proximal gear free-wheels; the inner link stays here.
      broken_away_ = true;
      inner_link_motor_counts_ = motor_counts_;
    }
  }
  double upper = range_counts();
  if (broken_away_) {
    const double inner_rad = inner_link_motor_counts_ * kRadPerMotorCount / kFingerInnerRatio;
    upper = std::min(
        upper, (kFingertipMaxRad + inner_rad) * kFingertipRatioAfterBreakaway / kRadPerMotorCount);
  }
  const double next = motor_counts_ + velocity_counts_per_s_ * dt_s;
  motor_counts_ = std::clamp(next, 0.0, upper);
  if (motor_counts_ != next) {
    velocity_counts_per_s_ = 0.0;  // at a stop
  }
  if (broken_away_ && motor_counts_ <= inner_link_motor_counts_) {
    broken_away_ = false;  // opened back to where the gear re-engages
  }
  if (!broken_away_) {
    inner_link_motor_counts_ = motor_counts_;
  }
}

void PuckJointModel::drive_velocity(double velocity_counts_per_s, double max_accel_counts_per_s2,
                                    double dt_s, const FingerContact& contact) noexcept {
  integrate(velocity_counts_per_s, max_accel_counts_per_s2, dt_s, contact);
}

bool PuckJointModel::drive_to(double target_counts, double max_velocity_counts_per_s,
                              double max_accel_counts_per_s2, double dt_s,
                              const FingerContact& contact) noexcept {
  target_counts = std::clamp(target_counts, 0.0, range_counts());
  const double error = target_counts - motor_counts_;
  // Arrived once at the target with no more speed than one substep can shed;
  // the last braking step is taken here so that it, too, respects max_accel.
  if (std::abs(error) < 0.5 &&
      std::abs(velocity_counts_per_s_) <= max_accel_counts_per_s2 * dt_s * (1.0 + 1e-9)) {
    velocity_counts_per_s_ = 0.0;
    return true;
  }
  // Fastest speed from which braking by max_accel per substep still stops
  // exactly at the target: n substeps of braking cover a·dt²·n(n+1)/2, and
  // the remainder is spread evenly over those substeps.
  const double distance = std::abs(error);
  const double unit = max_accel_counts_per_s2 * dt_s * dt_s;
  const double n = std::floor(std::sqrt(0.25 + 2.0 * distance / unit) - 0.5);
  const double remainder = distance - unit * n * (n + 1.0) / 2.0;
  const double braking_speed = n * max_accel_counts_per_s2 * dt_s + remainder / ((n + 1.0) * dt_s);
  const double speed = std::min({max_velocity_counts_per_s, braking_speed, std::abs(error) / dt_s});
  integrate(std::copysign(speed, error), max_accel_counts_per_s2, dt_s, contact);
  const double after = target_counts - motor_counts_;
  if (after == 0.0 || (after > 0.0) != (error > 0.0)) {
    motor_counts_ = target_counts;  // reached within this substep; the next one stops
    if (!broken_away_) {
      inner_link_motor_counts_ = motor_counts_;
    }
  }
  return false;
}

double PuckJointModel::joint_encoder_counts() const noexcept {
  return inner_link_motor_counts_ * kJointEncoderRatio / kFingerInnerRatio;
}

FingerLinkAngles PuckJointModel::finger_angles() const noexcept {
  FingerLinkAngles angles;
  angles.inner_rad = inner_link_motor_counts_ * kRadPerMotorCount / kFingerInnerRatio;
  angles.fingertip_rad =
      broken_away_
          ? motor_counts_ * kRadPerMotorCount / kFingertipRatioAfterBreakaway - angles.inner_rad
          : angles.inner_rad / 3.0;
  return angles;
}

double PuckJointModel::spread_angle_rad() const noexcept {
  return motor_counts_ * kRadPerMotorCount / kSpreadRatio;
}

}  // namespace sim
