// The Barrett bus analyser; see barrett_motion_audit.hpp.
#include "sim/barrett_motion_audit.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>

#include "sim/puck_joint_model.hpp"

namespace sim {

namespace {

// Host -> puck IDs: FROM (bits 9..5) is the host, node 0 (devices.md §A).
bool sent_by_host(const hal::CanFrame& frame) noexcept {
  return !frame.extended && !frame.remote && (frame.id & barrett::kFromMask) == 0;
}

// The SET value: 16-bit (DLC 4) or 32-bit (DLC 6) little-endian from data[2].
std::int32_t set_value(const hal::CanFrame& frame) noexcept {
  std::uint32_t bits = frame.data[2] | (static_cast<std::uint32_t>(frame.data[3]) << 8);
  if (frame.dlc >= 6) {
    bits |= (static_cast<std::uint32_t>(frame.data[4]) << 16) |
            (static_cast<std::uint32_t>(frame.data[5]) << 24);
    return static_cast<std::int32_t>(bits);
  }
  return static_cast<std::int16_t>(bits);
}

// Puck index 0..3 of a hand node (11..14), or kPuckCount.
std::size_t puck_of_node(std::uint32_t node) noexcept {
  return node >= barrett::kFirstHandNode && node < barrett::kFirstHandNode + barrett::kPuckCount
             ? node - barrett::kFirstHandNode
             : barrett::kPuckCount;
}

// The group addresses that reach the hand's pucks.
bool reaches_hand(std::uint32_t group) noexcept {
  return group == barrett::kGroupWholeBus || group == barrett::kGroupHand;
}

bool is_motion_mode(std::int32_t mode) noexcept {
  using barrett::Mode;
  return mode == static_cast<std::int32_t>(Mode::duty) ||
         mode == static_cast<std::int32_t>(Mode::torque) ||
         mode == static_cast<std::int32_t>(Mode::velocity) ||
         mode == static_cast<std::int32_t>(Mode::trapezoidal);
}

bool is_motion_command(std::int32_t command) noexcept {
  return command >= barrett::cmd::HI && command <= barrett::cmd::O;
}

}  // namespace

MotionAuditLimits motion_audit_limits(
    const std::array<JointEnvelope, barrett::kPuckCount>& per_puck, double max_close_torque_nm,
    double period_s) noexcept {
  namespace units = barrett_units;
  constexpr double kIpnm = 20000.0;
  MotionAuditLimits limits;
  for (std::size_t puck = 0; puck < barrett::kPuckCount; ++puck) {
    const double ratio =
        puck == barrett::kSpreadIndex ? units::kSpreadRatio : units::kFingerInnerRatio;
    const double counts_per_rad = ratio / units::kRadPerMotorCount;
    const JointEnvelope& joint = per_puck[puck];
    limits.min_p_counts[puck] =
        static_cast<std::int32_t>(std::floor(joint.min_rad * counts_per_rad));
    limits.max_p_counts[puck] =
        static_cast<std::int32_t>(std::ceil(joint.max_rad * counts_per_rad));
    limits.max_p_step_counts[puck] =
        static_cast<std::int32_t>(std::ceil(joint.max_step_rad * counts_per_rad));
  }
  limits.max_step_gap_ns = static_cast<hal::TimeNs>(1.5e9 * period_s);
  limits.max_mt =
      static_cast<std::int32_t>(std::ceil(max_close_torque_nm * kIpnm / units::kFingerInnerRatio));
  return limits;
}

const char* to_string(HostFrameKind kind) noexcept {
  switch (kind) {
    case HostFrameKind::not_from_host:
      return "not_from_host";
    case HostFrameKind::poll:
      return "poll";
    case HostFrameKind::motion:
      return "motion";
    case HostFrameKind::stop:
      return "stop";
    case HostFrameKind::hold:
      return "hold";
    case HostFrameKind::configuration:
      return "configuration";
  }
  return "?";
}

void BarrettMotionAudit::mark(hal::TimeNs at_ns) noexcept {
  figures_.mark_ns = at_ns;
  figures_.last_motion_before_mark_ns = figures_.last_motion_ns;
}

HostFrameKind BarrettMotionAudit::record(const hal::CanFrame& frame, hal::TimeNs at_ns) noexcept {
  if (!sent_by_host(frame)) {
    return HostFrameKind::not_from_host;
  }
  ++figures_.host_frames;
  const bool group = (frame.id & barrett::kGroupFlag) != 0;
  const std::uint32_t to = frame.id & barrett::kToMask;
  HostFrameKind kind = HostFrameKind::configuration;
  if (frame.dlc >= 1 && (frame.data[0] & barrett::kSetFlag) == 0) {
    kind = HostFrameKind::poll;
  } else if (frame.dlc == 8 && frame.data[0] == barrett::kPackedTorqueMarker) {
    kind = HostFrameKind::motion;
    ++figures_.packed_torque_frames;
  } else if (frame.dlc == 4 || frame.dlc == 6) {
    const auto property = static_cast<std::uint8_t>(frame.data[0] & ~barrett::kSetFlag);
    kind = classify_set(to, group, property, set_value(frame), at_ns);
  }

  const bool after_mark = figures_.mark_ns && at_ns >= *figures_.mark_ns;
  if (kind == HostFrameKind::motion) {
    ++figures_.motion_frames;
    figures_.last_motion_ns = at_ns;
    if (after_mark) {
      figures_.last_motion_after_mark_ns = at_ns;
      if (figures_.first_stop_after_mark_ns) {
        ++figures_.motion_after_stop;
      }
    }
  } else if (kind == HostFrameKind::stop) {
    ++figures_.stop_frames;
    if (after_mark && !figures_.first_stop_after_mark_ns) {
      figures_.first_stop_after_mark_ns = at_ns;
    }
  }
  return kind;
}

HostFrameKind BarrettMotionAudit::classify_set(std::uint32_t to, bool group, std::uint8_t property,
                                               std::int32_t value, hal::TimeNs at_ns) noexcept {
  namespace prop = barrett::prop;
  switch (property) {
    case prop::MODE:
      break_chains(to, group);
      if (value == static_cast<std::int32_t>(barrett::Mode::idle)) {
        return HostFrameKind::stop;
      }
      if (value == static_cast<std::int32_t>(barrett::Mode::pid)) {
        return HostFrameKind::hold;
      }
      return is_motion_mode(value) ? HostFrameKind::motion : HostFrameKind::configuration;
    case prop::CMD:
      break_chains(to, group);
      if (value == barrett::cmd::T) {
        return HostFrameKind::stop;
      }
      return is_motion_command(value) ? HostFrameKind::motion : HostFrameKind::configuration;
    case prop::P: {
      bool moved = false;
      if (!group) {
        const std::size_t puck = puck_of_node(to);
        if (puck < barrett::kPuckCount) {
          record_p(puck, value, at_ns, moved);
        }
      } else if (reaches_hand(to)) {
        for (std::size_t puck = 0; puck < barrett::kPuckCount; ++puck) {
          record_p(puck, value, at_ns, moved);
        }
      }
      return moved ? HostFrameKind::motion : HostFrameKind::hold;
    }
    case prop::E:
    case prop::M:
    case prop::V:
    case prop::T:
      return HostFrameKind::motion;
    case prop::MT:
      if (value > limits_.max_mt || value < 0) {
        ++figures_.mt_over_limit;
      }
      return HostFrameKind::configuration;
    default:
      return HostFrameKind::configuration;
  }
}

void BarrettMotionAudit::record_p(std::size_t puck, std::int32_t counts, hal::TimeNs at_ns,
                                  bool& moved) noexcept {
  ++figures_.p_setpoints;
  if (counts < limits_.min_p_counts[puck] || counts > limits_.max_p_counts[puck]) {
    ++figures_.p_out_of_range;
  } else if (counts <= limits_.min_p_counts[puck] + 1 || counts >= limits_.max_p_counts[puck] - 1) {
    ++figures_.p_at_range_end;
  }
  PuckSetpoint& setpoint = pucks_[puck];
  if (!setpoint.last_p || *setpoint.last_p != counts) {
    moved = true;
  }
  if (setpoint.last_p && setpoint.chain && at_ns - setpoint.last_p_ns <= limits_.max_step_gap_ns) {
    const std::int32_t step = std::abs(counts - *setpoint.last_p);
    figures_.max_p_step_counts[puck] = std::max(figures_.max_p_step_counts[puck], step);
    if (step > limits_.max_p_step_counts[puck]) {
      ++figures_.p_step_over_limit;
    }
  }
  setpoint.last_p = counts;
  setpoint.last_p_ns = at_ns;
  setpoint.chain = true;
}

void BarrettMotionAudit::break_chains(std::uint32_t to, bool group) noexcept {
  if (!group) {
    const std::size_t puck = puck_of_node(to);
    if (puck < barrett::kPuckCount) {
      pucks_[puck].chain = false;
    }
    return;
  }
  if (reaches_hand(to)) {
    for (PuckSetpoint& setpoint : pucks_) {
      setpoint.chain = false;
    }
  }
}

}  // namespace sim
