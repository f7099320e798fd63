// Per-DOF limiting of setpoints: position, speed (with a braking profile so
// the acceleration bound can stop the joint at its target), acceleration and
// per-cycle step.
#include "firmware/safety_envelope.hpp"

#include <algorithm>
#include <cmath>

namespace firmware {

SafetyEnvelope::SafetyEnvelope(const EnvelopeLimits& limits, double period_s) noexcept
    : limits_(limits), period_s_(period_s) {
  limits_.dof_count = std::min<std::uint32_t>(limits_.dof_count, kMaxHandDofs);
  for (std::size_t dof = 0; dof < dof_count(); ++dof) {
    setpoint_[dof] = limits_.dofs[dof].min_rad;
  }
}

void SafetyEnvelope::reset(std::span<const double> measured_rad) noexcept {
  for (std::size_t dof = 0; dof < dof_count(); ++dof) {
    const DofLimits& limit = limits_.dofs[dof];
    const double measured = dof < measured_rad.size() && std::isfinite(measured_rad[dof])
                                ? measured_rad[dof]
                                : limit.min_rad;
    setpoint_[dof] = std::clamp(measured, limit.min_rad, limit.max_rad);
    velocity_rad_s_[dof] = 0.0;
  }
}

std::span<const double> SafetyEnvelope::apply(std::span<const double> targets_rad) noexcept {
  for (std::size_t dof = 0; dof < dof_count(); ++dof) {
    const DofLimits& limit = limits_.dofs[dof];
    double target = dof < targets_rad.size() ? targets_rad[dof] : setpoint_[dof];
    if (!std::isfinite(target)) {
      ++rejected_targets_;
      target = setpoint_[dof];
    }
    target = std::clamp(target, limit.min_rad, limit.max_rad);
    const double error = target - setpoint_[dof];
    // Fastest speed from which the joint can still brake to the target in
    // whole cycles: v*dt + (v - a*dt)*dt + ... <= |error| (the discrete form
    // of sqrt(2*a*|error|), so the last braking step does not overshoot).
    const double speed_step = limit.max_acceleration_rad_s2 * period_s_;
    const double braking_speed =
        speed_step * (std::sqrt(2.0 * std::abs(error) / (speed_step * period_s_) + 0.25) - 0.5);
    const double speed_bound = std::min(limit.max_velocity_rad_s, braking_speed);
    double velocity = std::clamp(error / period_s_, -speed_bound, speed_bound);
    velocity =
        std::clamp(velocity, velocity_rad_s_[dof] - speed_step, velocity_rad_s_[dof] + speed_step);
    const double step = std::clamp(velocity * period_s_, -limit.max_step_rad, limit.max_step_rad);
    const double next = std::clamp(setpoint_[dof] + step, limit.min_rad, limit.max_rad);
    velocity_rad_s_[dof] = (next - setpoint_[dof]) / period_s_;
    setpoint_[dof] = next;
  }
  return setpoint();
}

double SafetyEnvelope::limit_close_torque(double requested_nm) const noexcept {
  if (!std::isfinite(requested_nm)) {
    return std::isinf(requested_nm) && requested_nm > 0 ? limits_.max_close_torque_nm : 0.0;
  }
  return std::clamp(requested_nm, 0.0, limits_.max_close_torque_nm);
}

}  // namespace firmware
