// The safety envelope (DESIGN.md §6): applied to every setpoint after the
// planner and the interaction state machine, whatever they asked for.
// Guarantees per DOF and per cycle: the setpoint stays inside the joint
// limits, moves at most min(max_velocity * period, max_step), and changes
// speed by at most max_acceleration * period (the joint limit wins over the
// acceleration bound if the two ever conflict). Non-finite targets hold the
// present setpoint. Close torques are clamped to the configured maximum.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <span>

#include "firmware/hand_limits.hpp"

namespace firmware {

struct DofLimits {
  double min_rad = 0.0;
  double max_rad = 0.0;
  double max_velocity_rad_s = 0.0;
  double max_acceleration_rad_s2 = 0.0;
  double max_step_rad = 0.0;  // bound on the setpoint change in one cycle
};

struct EnvelopeLimits {
  std::uint32_t dof_count = 0;
  std::array<DofLimits, kMaxHandDofs> dofs{};
  double max_close_torque_nm = 0.0;
};

class SafetyEnvelope {
 public:
  SafetyEnvelope(const EnvelopeLimits& limits, double period_s) noexcept;

  // Starts from a measured posture at rest (clamped into the limits).
  // \note real-time safe
  void reset(std::span<const double> measured_rad) noexcept;

  // One cycle: moves the setpoint toward targets_rad within the envelope and
  // returns it (dof_count() values). Also counts rejected (non-finite) targets.
  // \note real-time safe
  std::span<const double> apply(std::span<const double> targets_rad) noexcept;

  // Clamps a requested close torque into [0, max_close_torque_nm]; NaN gives 0.
  // \note real-time safe
  double limit_close_torque(double requested_nm) const noexcept;

  std::span<const double> setpoint() const noexcept { return {setpoint_.data(), dof_count()}; }
  std::size_t dof_count() const noexcept { return limits_.dof_count; }
  std::uint64_t rejected_targets() const noexcept { return rejected_targets_; }

 private:
  EnvelopeLimits limits_;
  double period_s_;
  std::array<double, kMaxHandDofs> setpoint_{};
  std::array<double, kMaxHandDofs> velocity_rad_s_{};
  std::uint64_t rejected_targets_ = 0;
};

}  // namespace firmware
