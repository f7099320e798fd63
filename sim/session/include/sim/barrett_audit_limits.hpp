// The bus analyser's limits (sim::MotionAuditLimits, in the pucks' units)
// from a controller configuration's safety envelope: what the Barrett hand
// rig and the envelope property test judge the CAN frames against.
#pragma once

#include "firmware/controller_config.hpp"
#include "sim/barrett_motion_audit.hpp"

namespace sim {

// Each joint's range and its largest step per RT cycle (the smaller of the
// velocity limit over one period and the envelope's step limit), mapped from
// the configuration's DOFs (spread, f1, f2, f3) to the pucks (F1, F2, F3,
// spread). A configuration without the Barrett's four DOFs gives zero
// ranges, which every P setpoint violates.
MotionAuditLimits barrett_audit_limits(const firmware::ControllerConfig& config) noexcept;

}  // namespace sim
