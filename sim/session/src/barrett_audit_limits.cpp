#include "sim/barrett_audit_limits.hpp"

#include <algorithm>
#include <array>

namespace sim {

MotionAuditLimits barrett_audit_limits(const firmware::ControllerConfig& config) noexcept {
  const firmware::EnvelopeLimits envelope = config.envelope_limits();
  std::array<JointEnvelope, barrett::kPuckCount> per_puck{};
  constexpr std::size_t kBarrettDofCount = 4;
  for (std::size_t puck = 0; puck < barrett::kPuckCount && envelope.dof_count == kBarrettDofCount;
       ++puck) {
    const firmware::DofLimits& dof = envelope.dofs[puck == barrett::kSpreadIndex ? 0 : puck + 1];
    per_puck[puck] = {dof.min_rad, dof.max_rad,
                      std::min(dof.max_velocity_rad_s * config.period_s(), dof.max_step_rad)};
  }
  return motion_audit_limits(per_puck, config.max_close_torque_nm, config.period_s());
}

}  // namespace sim
