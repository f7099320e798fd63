// The bus analyser's reading of host frames, frame by frame from devices.md
// §A: what moves a motor, what stops or holds it, and the setpoint checks.
#include "sim/barrett_motion_audit.hpp"

#include <gtest/gtest.h>

#include <cstdint>
#include <initializer_list>

#include "can_frames.hpp"
#include "puck_properties.hpp"
#include "test_support/test_time.hpp"

namespace {

using sim::HostFrameKind;

using test_support::kMs;

using sim_test::frame;

// SET of a 32-bit property: 0x80|id, 0, value little-endian (DLC 6).
hal::CanFrame set32(std::uint32_t id, std::uint8_t property, std::int32_t value) {
  const auto v = static_cast<std::uint32_t>(value);
  return frame(id, {static_cast<std::uint8_t>(0x80 | property), 0, static_cast<std::uint8_t>(v),
                    static_cast<std::uint8_t>(v >> 8), static_cast<std::uint8_t>(v >> 16),
                    static_cast<std::uint8_t>(v >> 24)});
}
hal::CanFrame set16(std::uint32_t id, std::uint8_t property, std::int32_t value) {
  const auto v = static_cast<std::uint32_t>(value);
  return frame(id, {static_cast<std::uint8_t>(0x80 | property), 0, static_cast<std::uint8_t>(v),
                    static_cast<std::uint8_t>(v >> 8)});
}

using namespace sim_test::puck_property;
constexpr std::uint32_t kF1 = 11, kSpread = 14, kHandGroup = 0x405;

sim::MotionAuditLimits limits() {
  sim::MotionAuditLimits l;
  l.min_p_counts = {0, 0, 0, 0};
  l.max_p_counts = {199111, 199111, 199111, 35840};
  l.max_p_step_counts = {326, 326, 326, 23};
  l.max_step_gap_ns = 3 * kMs;
  l.max_mt = 96;
  return l;
}

TEST(BarrettMotionAudit, ClassifiesEachHostFrameByTheProtocolFacts) {
  sim::BarrettMotionAudit audit(limits());
  EXPECT_EQ(audit.record(frame(kHandGroup, {kP}), 0), HostFrameKind::poll);  // GET P
  EXPECT_EQ(audit.record(set16(kHandGroup, kMode, 0), 0), HostFrameKind::stop);
  EXPECT_EQ(audit.record(set16(kHandGroup, kMode, 3), 0), HostFrameKind::hold);
  EXPECT_EQ(audit.record(set16(kF1, kMode, 5), 0), HostFrameKind::motion);  // trapezoidal
  EXPECT_EQ(audit.record(set16(kF1, kMode, 2), 0), HostFrameKind::motion);  // torque
  EXPECT_EQ(audit.record(set16(kF1, kCmd, 18), 0), HostFrameKind::motion);  // C
  EXPECT_EQ(audit.record(set16(kF1, kCmd, 21), 0), HostFrameKind::stop);    // T
  EXPECT_EQ(audit.record(set16(kF1, kCmd, 13), 0), HostFrameKind::motion);  // HI
  EXPECT_EQ(audit.record(set32(kF1, kE, 1000), 0), HostFrameKind::motion);
  EXPECT_EQ(audit.record(set16(kF1, kV, 10), 0), HostFrameKind::motion);
  EXPECT_EQ(audit.record(set16(kF1, kTstop, 0), 0), HostFrameKind::configuration);
  EXPECT_EQ(audit.record(set16(kF1, kMt, 50), 0), HostFrameKind::configuration);
  hal::CanFrame torque = frame(kHandGroup, {0xAA, 0, 0, 0, 0, 0, 0, 0});
  EXPECT_EQ(audit.record(torque, 0), HostFrameKind::motion);
  // A puck's reply (FROM = 11) is not the host's.
  EXPECT_EQ(audit.record(set16(0x566, kMode, 5), 0), HostFrameKind::not_from_host);
  EXPECT_EQ(audit.figures().host_frames, 13U);
  EXPECT_EQ(audit.figures().stop_frames, 2U);
  EXPECT_EQ(audit.figures().packed_torque_frames, 1U);
}

TEST(BarrettMotionAudit, ANewPositionMovesAndTheSameOneHolds) {
  sim::BarrettMotionAudit audit(limits());
  EXPECT_EQ(audit.record(set32(kF1, kP, 1000), 0), HostFrameKind::motion);
  EXPECT_EQ(audit.record(set32(kF1, kP, 1000), 2 * kMs), HostFrameKind::hold);
  EXPECT_EQ(audit.record(set32(kF1, kP, 1100), 4 * kMs), HostFrameKind::motion);
  EXPECT_EQ(audit.figures().max_p_step_counts[0], 100);
  EXPECT_EQ(audit.figures().p_setpoints, 3U);
}

TEST(BarrettMotionAudit, SetpointsOutsideTheRangeOrOverTheSlewLimitAreCounted) {
  sim::BarrettMotionAudit audit(limits());
  audit.record(set32(kSpread, kP, 100), 0);
  audit.record(set32(kSpread, kP, 124), 2 * kMs);    // 24 > 23
  audit.record(set32(kSpread, kP, 36000), 4 * kMs);  // out of range, and a jump
  audit.record(set32(kF1, kP, -1), 4 * kMs);
  audit.record(set16(kF1, kMt, 97), 4 * kMs);
  EXPECT_EQ(audit.figures().p_step_over_limit, 2U);
  EXPECT_EQ(audit.figures().p_out_of_range, 2U);
  EXPECT_EQ(audit.figures().mt_over_limit, 1U);
}

TEST(BarrettMotionAudit, StepsAreJudgedOnlyBetweenConsecutiveStreamedSetpoints) {
  sim::BarrettMotionAudit audit(limits());
  audit.record(set32(kF1, kP, 0), 0);
  audit.record(set32(kF1, kP, 5000), 10 * kMs);  // cycles apart: a new stream
  audit.record(set16(kHandGroup, kMode, 3), 11 * kMs);
  audit.record(set32(kF1, kP, 9000), 12 * kMs);  // after a MODE: starts again
  EXPECT_EQ(audit.figures().p_step_over_limit, 0U);
  // A group P reaches every puck.
  audit.record(set32(kHandGroup, kP, 9100), 14 * kMs);
  EXPECT_EQ(audit.figures().max_p_step_counts[0], 100);
  EXPECT_EQ(audit.figures().p_setpoints, 7U);
}

TEST(BarrettMotionAudit, KeepsTheTimesAroundTheMarkAndMotionAfterTheStop) {
  sim::BarrettMotionAudit audit(limits());
  audit.record(set32(kF1, kP, 10), 1 * kMs);
  audit.record(set32(kF1, kP, 20), 3 * kMs);
  audit.mark(4 * kMs);
  audit.record(set32(kF1, kP, 30), 5 * kMs);
  audit.record(set16(kHandGroup, kMode, 0), 7 * kMs);
  audit.record(set32(kF1, kP, 30), 9 * kMs);  // the same value: holds, allowed
  EXPECT_EQ(audit.figures().motion_after_stop, 0U);
  audit.record(set16(kF1, kCmd, 20), 11 * kMs);  // O after the stop
  const sim::MotionAuditFigures& figures = audit.figures();
  EXPECT_EQ(figures.last_motion_before_mark_ns, 3 * kMs);
  EXPECT_EQ(figures.first_stop_after_mark_ns, 7 * kMs);
  EXPECT_EQ(figures.last_motion_after_mark_ns, 11 * kMs);
  EXPECT_EQ(figures.motion_after_stop, 1U);
}

}  // namespace
