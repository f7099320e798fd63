// Joint conversions; ratios and CTS come from JointConversion so a hand with
// other gearing or CTS read from the puck is a configuration change.
#include "drivers/barrett/conversions.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "drivers/barrett/frame_codec.hpp"

namespace drivers::barrett {
namespace {

constexpr double kTwoPi = 2.0 * std::numbers::pi;

double rad_per_count(double ratio, const JointConversion& c) noexcept {
  return kTwoPi / (c.counts_per_motor_rev * ratio);
}

std::int32_t to_counts(double rad, double ratio, const JointConversion& c) noexcept {
  const double counts = std::round(rad / rad_per_count(ratio, c));
  if (std::isnan(counts)) {
    return 0;  // never turn a NaN into undefined behaviour; the envelope rejects NaN upstream
  }
  const double limit = static_cast<double>(INT32_MAX);
  return static_cast<std::int32_t>(std::clamp(counts, -limit, limit));
}

}  // namespace

double finger_inner_rad_from_counts(std::int32_t motor_counts, const JointConversion& c) noexcept {
  return motor_counts * rad_per_count(c.finger_inner_ratio, c);
}

std::int32_t finger_counts_from_inner_rad(double inner_rad, const JointConversion& c) noexcept {
  return to_counts(inner_rad, c.finger_inner_ratio, c);
}

double spread_rad_from_counts(std::int32_t motor_counts, const JointConversion& c) noexcept {
  return motor_counts * rad_per_count(c.spread_ratio, c);
}

std::int32_t spread_counts_from_rad(double spread_rad, const JointConversion& c) noexcept {
  return to_counts(spread_rad, c.spread_ratio, c);
}

double joint_encoder_rad_from_counts(std::int32_t joint_counts, const JointConversion& c) noexcept {
  return joint_counts * kTwoPi / c.joint_encoder_counts_per_rev;
}

FingerAngles finger_angles(std::int32_t motor_counts, std::optional<std::int32_t> joint_counts,
                           const JointConversion& c) noexcept {
  FingerAngles angles;
  const bool broken_away = joint_counts.has_value() && *joint_counts != 0 &&
                           static_cast<double>(motor_counts) / static_cast<double>(*joint_counts) >
                               c.breakaway_count_ratio;
  if (broken_away) {
    angles.broken_away = true;
    angles.inner_rad = joint_encoder_rad_from_counts(*joint_counts, c);
    angles.fingertip_rad =
        motor_counts * rad_per_count(c.finger_distal_ratio, c) - angles.inner_rad;
  } else {
    angles.inner_rad = finger_inner_rad_from_counts(motor_counts, c);
    angles.fingertip_rad = angles.inner_rad / 3.0;
  }
  return angles;
}

std::int32_t puck_torque_from_joint_nm(double joint_nm, double ratio,
                                       const JointConversion& c) noexcept {
  const double units = std::round(joint_nm * c.ipnm / ratio);
  if (std::isnan(units)) {
    return 0;
  }
  const auto limit = static_cast<double>(kPackedTorqueLimit);
  return static_cast<std::int32_t>(std::clamp(units, -limit, limit));
}

}  // namespace drivers::barrett
