// Encoder counts <-> joint radians and joint torque -> puck torque units for
// the BH8-280/282 (devices.md §A "Conversions", §B breakaway). Device units
// stop here: everything above drivers/ sees radians and newton-metres.
#pragma once

#include <cstdint>
#include <optional>

namespace drivers::barrett {

struct JointConversion {
  double counts_per_motor_rev = 4096.0;  // CTS
  double finger_inner_ratio = 125.0;     // motor : inner link
  double finger_distal_ratio = 93.75;    // motor : fingertip, against the palm
  double spread_ratio = 17.5;
  double joint_encoder_counts_per_rev = 4096.0 * 50.0;  // JP on the BH8-282
  // pyHand's breakaway test: motor counts / JP counts above this means the
  // TorqueSwitch has let go (2.5 while the inner link still follows).
  double breakaway_count_ratio = 3.0;
  double ipnm = 20000.0;  // puck torque units per N·m of motor torque (IPNM)
};

double finger_inner_rad_from_counts(std::int32_t motor_counts, const JointConversion& c) noexcept;
std::int32_t finger_counts_from_inner_rad(double inner_rad, const JointConversion& c) noexcept;
double spread_rad_from_counts(std::int32_t motor_counts, const JointConversion& c) noexcept;
std::int32_t spread_counts_from_rad(double spread_rad, const JointConversion& c) noexcept;
double joint_encoder_rad_from_counts(std::int32_t joint_counts, const JointConversion& c) noexcept;

struct FingerAngles {
  double inner_rad = 0.0;
  double fingertip_rad = 0.0;  // DH theta3 relative to the inner link
  bool broken_away = false;
};

// Without JP (BH8-280) the fingertip is always 1/3 of the inner angle. With
// JP (BH8-282), once the TorqueSwitch has broken away, the inner angle comes
// from JP and the fingertip from motor/93.75 minus it.
FingerAngles finger_angles(std::int32_t motor_counts, std::optional<std::int32_t> joint_counts,
                           const JointConversion& c) noexcept;

// Puck T for a joint torque: joint N·m x IPNM / ratio, saturated at +-8191.
std::int32_t puck_torque_from_joint_nm(double joint_nm, double ratio,
                                       const JointConversion& c) noexcept;

}  // namespace drivers::barrett
