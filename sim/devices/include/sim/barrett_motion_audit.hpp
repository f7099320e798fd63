// A bus analyser for the Barrett hand's CAN bus: it reads every frame the
// host sends, as a logic analyser on the wire would, and judges what the
// motors were told. Frames are decoded from the protocol facts of devices.md
// §A (sim::barrett, the emulator's side), not with the driver's codec, so a
// fault test measures the controller from outside: when the last motion
// command went out after a fault, whether anything but stop/hold followed
// the stop, and whether any position setpoint left the joint range or
// stepped further than the slew limit.
//
// Kinds: a GET is a poll; SET MODE IDLE and CMD T stop; SET MODE PID holds
// where the motor is; SET P to a value other than the last one to that
// puck, SET E/M/V/T, the packed torque frame, MODE DUTY/TORQUE/VELOCITY/
// TRAPEZOIDAL and CMD HI/IC/IO/TC/TO/C/M/O make a motor move (motion); any
// other SET configures (TSTOP, MT, ...). Re-sending the same P holds.
// \note allocation-free; one thread
#pragma once

#include <array>
#include <cstdint>
#include <optional>

#include "hal/can_bus.hpp"
#include "hal/clock.hpp"
#include "sim/barrett_puck_protocol.hpp"

namespace sim {

enum class HostFrameKind : std::uint8_t { not_from_host, poll, motion, stop, hold, configuration };

const char* to_string(HostFrameKind kind) noexcept;

// Limits in the pucks' own units (motor encoder counts; MT in puck torque
// units), index 0..3 = F1, F2, F3, spread.
struct MotionAuditLimits {
  std::array<std::int32_t, barrett::kPuckCount> min_p_counts{};
  std::array<std::int32_t, barrett::kPuckCount> max_p_counts{};
  // Largest change between two P setpoints to one puck in consecutive
  // cycles (no MODE or CMD between them, at most max_step_gap_ns apart).
  std::array<std::int32_t, barrett::kPuckCount> max_p_step_counts{};
  hal::TimeNs max_step_gap_ns = 3'000'000;
  std::int32_t max_mt = barrett::kPackedTorqueLimit;
};

// One joint's envelope in SI units: its range and the largest setpoint
// change in one RT cycle.
struct JointEnvelope {
  double min_rad = 0.0;
  double max_rad = 0.0;
  double max_step_rad = 0.0;
};

// The limits in the pucks' units from devices.md's conversions (CTS 4096,
// 125:1 fingers, 17.5:1 spread; MT = N·m x IPNM 20000 / 125), each rounded
// outward by up to one count. per_puck: F1, F2, F3, spread.
MotionAuditLimits motion_audit_limits(
    const std::array<JointEnvelope, barrett::kPuckCount>& per_puck, double max_close_torque_nm,
    double period_s) noexcept;

struct MotionAuditFigures {
  std::uint64_t host_frames = 0;
  std::uint64_t motion_frames = 0;
  std::uint64_t stop_frames = 0;
  std::optional<hal::TimeNs> last_motion_ns;
  // Relative to mark(): the last motion before it, the last after it, the
  // first stop after it, and motion commands after that stop.
  std::optional<hal::TimeNs> mark_ns;
  std::optional<hal::TimeNs> last_motion_before_mark_ns;
  std::optional<hal::TimeNs> last_motion_after_mark_ns;
  std::optional<hal::TimeNs> first_stop_after_mark_ns;
  std::uint64_t motion_after_stop = 0;
  // Position setpoints.
  std::uint64_t p_setpoints = 0;
  std::uint64_t p_out_of_range = 0;
  std::uint64_t p_step_over_limit = 0;
  std::uint64_t p_at_range_end = 0;  // within one count of min or max
  std::array<std::int32_t, barrett::kPuckCount> max_p_step_counts{};
  std::uint64_t mt_over_limit = 0;
  std::uint64_t packed_torque_frames = 0;
};

class BarrettMotionAudit {
 public:
  explicit BarrettMotionAudit(const MotionAuditLimits& limits) noexcept : limits_(limits) {}

  // One frame seen on the bus at at_ns (any sender; only the host's count).
  HostFrameKind record(const hal::CanFrame& frame, hal::TimeNs at_ns) noexcept;

  // The moment a fault was injected: the figures after it are kept apart.
  void mark(hal::TimeNs at_ns) noexcept;

  const MotionAuditFigures& figures() const noexcept { return figures_; }
  const MotionAuditLimits& limits() const noexcept { return limits_; }

 private:
  struct PuckSetpoint {
    std::optional<std::int32_t> last_p;
    hal::TimeNs last_p_ns = 0;
    bool chain = false;  // the last P and the next are consecutive setpoints
  };

  HostFrameKind classify_set(std::uint32_t to, bool group, std::uint8_t property,
                             std::int32_t value, hal::TimeNs at_ns) noexcept;
  void record_p(std::size_t puck, std::int32_t counts, hal::TimeNs at_ns, bool& moved) noexcept;
  void break_chains(std::uint32_t to, bool group) noexcept;

  MotionAuditLimits limits_;
  MotionAuditFigures figures_;
  std::array<PuckSetpoint, barrett::kPuckCount> pucks_{};
};

}  // namespace sim
