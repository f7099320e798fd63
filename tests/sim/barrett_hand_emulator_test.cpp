// The puck emulator answers the Barrett protocol byte for byte (devices.md §A).
#include "sim/barrett_hand_emulator.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "emulator_test_bench.hpp"
#include "puck_properties.hpp"

namespace {

using sim::BarrettEmulatorConfig;
using sim_test::EmulatorBench;
using sim_test::kMs;
using sim_test::payload;
using Bytes = std::vector<std::uint8_t>;

using namespace sim_test::puck_property;

TEST(BarrettHandEmulator, MonitorFirmwareAnswersStatZeroAtPowerUp) {
  EmulatorBench bench;
  const auto replies = bench.exchange(11, {kStat});
  ASSERT_EQ(replies.size(), 1u);
  EXPECT_EQ(replies[0].id, 0x566u);
  EXPECT_EQ(payload(replies[0]), (Bytes{0x85, 0x00, 0x00, 0x00}));
}

TEST(BarrettHandEmulator, MonitorFirmwareIgnoresPropertiesAboveTen) {
  EmulatorBench bench;
  EXPECT_TRUE(bench.exchange(11, {kMv}).empty());
  EXPECT_EQ(bench.exchange(11, {kMode}).size(), 1u);
}

TEST(BarrettHandEmulator, StatTwoWakesThePuckAndUnlocksTheFullTable) {
  EmulatorBench bench;
  bench.send(11, {0x85, 0x00, 0x02, 0x00});
  bench.run_for(kMs);
  auto replies = bench.exchange(11, {kStat});
  ASSERT_EQ(replies.size(), 1u);
  EXPECT_EQ(payload(replies[0]), (Bytes{0x85, 0x00, 0x02, 0x00}));
  replies = bench.exchange(11, {kMv});
  ASSERT_EQ(replies.size(), 1u);
  EXPECT_EQ(payload(replies[0]), (Bytes{0xAD, 0x00, 0xC8, 0x00}));  // MV = 200
  // The other pucks are still in Monitor.
  EXPECT_TRUE(bench.exchange(12, {kMv}).empty());
}

TEST(BarrettHandEmulator, BroadcastWakeUpReachesAllFourPucksWhichReplyOnGroupSix) {
  EmulatorBench bench;
  bench.wake_all();
  const auto replies = bench.exchange(0x400, {kStat});
  ASSERT_EQ(replies.size(), 4u);
  const std::uint32_t expected_ids[] = {0x566, 0x586, 0x5A6, 0x5C6};
  for (std::size_t i = 0; i < 4; ++i) {
    EXPECT_EQ(replies[i].id, expected_ids[i]);
    EXPECT_EQ(payload(replies[i]), (Bytes{0x85, 0x00, 0x02, 0x00}));
  }
}

TEST(BarrettHandEmulator, NewerFirmwareStartsOnItsOwnAfterTwoSeconds) {
  BarrettEmulatorConfig config;
  config.self_start_after_ns = 2000 * kMs;
  EmulatorBench bench(config);
  bench.run_for(1990 * kMs);
  auto replies = bench.exchange(11, {kStat});
  ASSERT_EQ(replies.size(), 1u);
  EXPECT_EQ(replies[0].data[2], 0);
  bench.run_for(20 * kMs);
  replies = bench.exchange(11, {kStat});
  ASSERT_EQ(replies.size(), 1u);
  EXPECT_EQ(replies[0].data[2], 2);
}

TEST(BarrettHandEmulator, ThirtyTwoBitPropertyReplyHasSixBytes) {
  EmulatorBench bench;
  bench.wake_all();
  const auto replies = bench.exchange(11, {kCt});
  ASSERT_EQ(replies.size(), 1u);
  // CT = 195000 = 0x0002F9B8, little-endian after 0x80|56 and 0.
  EXPECT_EQ(payload(replies[0]), (Bytes{0xB8, 0x00, 0xB8, 0xF9, 0x02, 0x00}));
}

TEST(BarrettHandEmulator, SetThenGetRoundTripsThirtyTwoBitValue) {
  EmulatorBench bench;
  bench.wake_all();
  bench.send(13, {0x80 | kDp, 0x00, 0x78, 0x56, 0x03, 0x00});
  bench.run_for(kMs);
  const auto replies = bench.exchange(13, {kDp});
  ASSERT_EQ(replies.size(), 1u);
  EXPECT_EQ(replies[0].id, 0x5A6u);
  EXPECT_EQ(payload(replies[0]), (Bytes{0xB2, 0x00, 0x78, 0x56, 0x03, 0x00}));
  EXPECT_EQ(bench.emulator.property(2, kDp), 0x035678);
}

TEST(BarrettHandEmulator, SixteenBitSetIsSignExtended) {
  EmulatorBench bench;
  bench.wake_all();
  bench.send(12, {0x80 | kT, 0x00, 0x9C, 0xFF});  // T = -100
  bench.run_for(kMs);
  EXPECT_EQ(bench.emulator.property(1, kT), -100);
  const auto replies = bench.exchange(12, {kT});
  ASSERT_EQ(replies.size(), 1u);
  EXPECT_EQ(payload(replies[0]), (Bytes{0xAA, 0x00, 0x9C, 0xFF}));
}

TEST(BarrettHandEmulator, StrainGaugeReplyStartsWith0x99AndReadsAboutTwoThousandUnloaded) {
  EmulatorBench bench;
  bench.wake_all();
  const auto replies = bench.exchange(11, {kSg});
  ASSERT_EQ(replies.size(), 1u);
  EXPECT_EQ(payload(replies[0]), (Bytes{0x99, 0x00, 0xD0, 0x07}));  // 2000
}

// Writes P in IDLE, which redefines the encoder reading, then reads the packed
// reply to GET P.
Bytes packed_position_after_defining(EmulatorBench& bench, std::int32_t counts) {
  bench.set_property(11, kP, counts);
  const auto replies = bench.exchange(11, {kP});
  EXPECT_EQ(replies.size(), 1u);
  if (replies.empty()) {
    return {};
  }
  EXPECT_EQ(replies[0].id, 0x563u);
  return payload(replies[0]);
}

TEST(BarrettHandEmulator, PackedPositionAtRangeExtremesAndNegativeValues) {
  EmulatorBench bench;
  bench.wake_all();
  // 22-bit two's complement, bits 21..16 in the low six bits, bit 7 set; the
  // second field is JP (0 here: the joint encoder was not redefined).
  EXPECT_EQ(packed_position_after_defining(bench, 2097151),
            (Bytes{0x9F, 0xFF, 0xFF, 0x80, 0x00, 0x00}));
  EXPECT_EQ(packed_position_after_defining(bench, -2097152),
            (Bytes{0xA0, 0x00, 0x00, 0x80, 0x00, 0x00}));
  EXPECT_EQ(packed_position_after_defining(bench, -1), (Bytes{0xBF, 0xFF, 0xFF, 0x80, 0x00, 0x00}));
  EXPECT_EQ(packed_position_after_defining(bench, 199111),
            (Bytes{0x83, 0x09, 0xC7, 0x80, 0x00, 0x00}));
  EXPECT_EQ(packed_position_after_defining(bench, 0), (Bytes{0x80, 0x00, 0x00, 0x80, 0x00, 0x00}));
}

TEST(BarrettHandEmulator, Bh8280PackedPositionHasThreeBytesAndHighBitIsConfigurable) {
  BarrettEmulatorConfig config;
  config.model = sim::BarrettHandModel::bh8_280;
  config.set_position_high_bit = false;
  EmulatorBench bench(config);
  bench.wake_all();
  EXPECT_EQ(packed_position_after_defining(bench, -2), (Bytes{0x3F, 0xFF, 0xFE}));
}

TEST(BarrettHandEmulator, SpreadPackedPositionHasNoJointEncoderField) {
  EmulatorBench bench;
  bench.wake_all();
  const auto replies = bench.exchange(0x405, {kP});
  ASSERT_EQ(replies.size(), 4u);
  EXPECT_EQ(replies[0].id, 0x563u);
  EXPECT_EQ(replies[0].dlc, 6);
  EXPECT_EQ(replies[3].id, 0x5C3u);
  EXPECT_EQ(replies[3].dlc, 3);
}

// Runs HI on one puck and returns the simulated time until MODE left HI.
hal::TimeNs hi_duration(EmulatorBench& bench, std::uint32_t node, std::size_t index) {
  bench.set_property(node, kCmd, 13);
  const hal::TimeNs start = bench.now;
  while (bench.emulator.hi_in_progress(index) && bench.now - start < 10'000 * kMs) {
    bench.run_for(kMs);
  }
  return bench.now - start;
}

TEST(BarrettHandEmulator, HiDrivesTheFingerToItsOpenStopZeroesPAndEndsInIdle) {
  EmulatorBench bench;  // F1 powers up 20000 counts from the stop
  bench.wake_all();
  bench.set_property(11, kCmd, 13);
  bench.run_for(100 * kMs);
  auto replies = bench.exchange(11, {kMode});
  ASSERT_EQ(replies.size(), 1u);
  EXPECT_NE(replies[0].data[2], 0) << "MODE must read non-zero while HI runs";
  bench.run_for(2000 * kMs);
  replies = bench.exchange(11, {kMode});
  EXPECT_EQ(payload(replies[0]), (Bytes{0x88, 0x00, 0x00, 0x00}));
  EXPECT_EQ(bench.emulator.property(0, kP), 0);
  EXPECT_DOUBLE_EQ(bench.emulator.joint(0).motor_counts(), 0.0);
}

TEST(BarrettHandEmulator, HiTakesTheAccelerationLimitedTravelPlusTheSettleTime) {
  EmulatorBench bench;
  bench.wake_all();
  // 20000 counts at ACCEL 200 (781250 counts/s²) never reaches MV:
  // sqrt(2 * 20000 / 781250) = 0.2263 s, then 0.2 s at the stop.
  const double seconds = static_cast<double>(hi_duration(bench, 11, 0)) * 1e-9;
  EXPECT_NEAR(seconds, 0.2263 + 0.2, 0.003);
}

TEST(BarrettHandEmulator, SpreadHiEndsHoldingInPidBecauseHoldIsSet) {
  EmulatorBench bench;
  bench.wake_all();
  hi_duration(bench, 14, 3);
  EXPECT_EQ(bench.emulator.property(3, kMode), 3);
}

TEST(BarrettHandEmulator, TrapezoidalMoveRespectsVelocityAndAccelerationLimits) {
  EmulatorBench bench;
  bench.wake_all();
  hi_duration(bench, 11, 0);
  bench.set_property(11, kE, 100000);
  bench.set_property(11, kMode, 5);
  const hal::TimeNs start = bench.now;
  double previous_velocity = 0.0;
  double max_speed = 0.0;
  double max_accel = 0.0;
  while (bench.emulator.property(0, kMode) == 5 && bench.now - start < 5000 * kMs) {
    bench.run_for(kMs);
    const double v = bench.emulator.joint(0).velocity_counts_per_s();
    max_speed = std::max(max_speed, std::abs(v));
    max_accel = std::max(max_accel, std::abs(v - previous_velocity) / 1e-3);
    previous_velocity = v;
  }
  // 0.256 s up, 0.256 s down, (100000 - 51200) / 200000 s at MV.
  EXPECT_NEAR(static_cast<double>(bench.now - start) * 1e-9, 0.756, 0.01);
  EXPECT_LE(max_speed, 200000.0 + 1e-6);
  EXPECT_LE(max_accel, 781250.0 * 1.0001);
  EXPECT_EQ(bench.emulator.property(0, kP), 100000);
  EXPECT_EQ(bench.emulator.property(0, kMode), 0) << "HOLD = 0: idle after the move";
}

TEST(BarrettHandEmulator, PidModeFollowsStreamedPosition) {
  EmulatorBench bench;
  bench.wake_all();
  hi_duration(bench, 12, 1);
  bench.set_property(12, kMode, 3);
  bench.set_property(12, kP, 50000);
  bench.run_for(1000 * kMs);
  EXPECT_EQ(bench.emulator.property(1, kP), 50000);
  EXPECT_EQ(bench.emulator.property(1, kMode), 3);
}

TEST(BarrettHandEmulator, VelocityModeRunsAtVCountsPerMillisecond) {
  EmulatorBench bench;
  bench.wake_all();
  hi_duration(bench, 11, 0);
  bench.set_property(11, kV, 100);
  bench.set_property(11, kMode, 4);
  bench.run_for(500 * kMs);
  EXPECT_NEAR(bench.emulator.joint(0).velocity_counts_per_s(), 100000.0, 1e-6);
}

TEST(BarrettHandEmulator, CommandMMovesToDefaultPosition) {
  EmulatorBench bench;
  bench.wake_all();
  hi_duration(bench, 13, 2);
  bench.set_property(0x405, kCmd, 19);
  bench.run_for(2000 * kMs);
  EXPECT_EQ(bench.emulator.property(2, kP), 45000);
}

// Packs four 14-bit values MSB-first after 0xAA (written apart from the
// emulator's decoder on purpose).
hal::CanFrame packed_torque(std::int32_t a, std::int32_t b, std::int32_t c, std::int32_t d) {
  std::uint64_t bits = 0;
  for (std::int32_t value : {a, b, c, d}) {
    bits = (bits << 14) | (static_cast<std::uint32_t>(value) & 0x3FFFu);
  }
  hal::CanFrame frame;
  frame.id = 0x405;
  frame.dlc = 8;
  frame.data[0] = 0xAA;
  for (int i = 7; i >= 1; --i) {
    frame.data[static_cast<std::size_t>(i)] = static_cast<std::uint8_t>(bits & 0xFF);
    bits >>= 8;
  }
  return frame;
}

TEST(BarrettHandEmulator, PackedTorqueSlotsFollowPidx) {
  for (const auto& [pidx, expected] : {std::pair{std::array<std::uint8_t, 4>{1, 2, 3, 4},
                                                 std::array<int, 4>{100, -200, 8191, -8191}},
                                       std::pair{std::array<std::uint8_t, 4>{3, 4, 1, 2},
                                                 std::array<int, 4>{8191, -8191, 100, -200}}}) {
    BarrettEmulatorConfig config;
    config.pidx = pidx;
    EmulatorBench bench(config);
    bench.wake_all();
    bench.host().send(packed_torque(100, -200, 8191, -8191), 0);
    bench.run_for(kMs);
    for (std::size_t i = 0; i < 4; ++i) {
      EXPECT_EQ(bench.emulator.property(i, kT), expected[i]) << "puck " << i;
    }
  }
}

class InnerLinkStop final : public sim::FingerContactHook {
 public:
  explicit InnerLinkStop(double inner_rad) : inner_rad_(inner_rad) {}
  sim::FingerContact finger_contact(std::size_t finger,
                                    const sim::FingerLinkAngles& angles) noexcept override {
    sim::FingerContact contact;
    contact.inner_link_held = finger == 0 && angles.inner_rad >= inner_rad_;
    contact.fingertip_held = finger == 0 && fingertip_stop_ && angles.fingertip_rad >= 0.6;
    contact.fingertip_torque_nm = contact.fingertip_held ? 0.5 : 0.0;
    return contact;
  }
  bool fingertip_stop_ = false;

 private:
  double inner_rad_;
};

TEST(BarrettHandEmulator, TorqueSwitchFreezesTheInnerLinkWhileTheFingertipKeepsClosing) {
  EmulatorBench bench;
  InnerLinkStop hook(0.5);
  bench.emulator.set_contact_hook(&hook);
  bench.wake_all();
  hi_duration(bench, 11, 0);
  bench.set_property(11, kE, 70000);
  bench.set_property(11, kMode, 5);
  bench.run_for(2000 * kMs);
  const sim::FingerLinkAngles angles = bench.emulator.finger_angles(0);
  EXPECT_TRUE(bench.emulator.joint(0).broken_away());
  EXPECT_NEAR(angles.inner_rad, 0.5, 0.01);
  // After breakaway: fingertip = motor / 93.75 - inner.
  const double motor_rad = 70000.0 * 2.0 * std::numbers::pi / 4096.0;
  EXPECT_NEAR(angles.fingertip_rad, motor_rad / 93.75 - angles.inner_rad, 1e-9);
  EXPECT_GT(angles.fingertip_rad, angles.inner_rad / 3.0 + 0.2);
  // JP reports the frozen inner link: inner * 4096 * 50 / 2pi counts.
  const auto replies = bench.exchange(11, {kP});
  ASSERT_EQ(replies.size(), 1u);
  const auto& d = replies[0].data;
  const std::int32_t jp = ((d[3] & 0x3F) << 16) | (d[4] << 8) | d[5];
  EXPECT_NEAR(jp, angles.inner_rad * 4096.0 * 50.0 / (2.0 * std::numbers::pi), 1.0);
  EXPECT_EQ(bench.emulator.property(0, kP), 70000);
}

TEST(BarrettHandEmulator, HeldFingertipStallsTheMotorAndLoadsTheStrainGauge) {
  EmulatorBench bench;
  InnerLinkStop hook(0.5);
  hook.fingertip_stop_ = true;
  bench.emulator.set_contact_hook(&hook);
  bench.wake_all();
  hi_duration(bench, 11, 0);
  bench.set_property(11, kE, 150000);
  bench.set_property(11, kMode, 5);
  bench.run_for(3000 * kMs);
  EXPECT_LT(bench.emulator.property(0, kP), 150000);
  EXPECT_NEAR(bench.emulator.finger_angles(0).fingertip_rad, 0.6, 0.01);
  EXPECT_EQ(bench.emulator.property(0, kSg), 3000);
}

TEST(BarrettHandEmulator, WithoutContactTheFingertipIsAThirdOfTheInnerLink) {
  EmulatorBench bench;
  bench.wake_all();
  hi_duration(bench, 11, 0);
  bench.set_property(11, kE, 81487);
  bench.set_property(11, kMode, 5);
  bench.run_for(2000 * kMs);
  const sim::FingerLinkAngles angles = bench.emulator.finger_angles(0);
  EXPECT_NEAR(angles.inner_rad, 1.0, 1e-4);  // about 81487 counts per radian
  EXPECT_NEAR(angles.fingertip_rad, angles.inner_rad / 3.0, 1e-12);
}

TEST(BarrettHandEmulator, SilentPuckNeitherAnswersNorMoves) {
  EmulatorBench bench;
  bench.wake_all();
  bench.emulator.set_puck_silent(1, true);
  EXPECT_EQ(bench.exchange(0x400, {kStat}).size(), 3u);
  bench.set_property(12, kCmd, 13);
  bench.run_for(1000 * kMs);
  EXPECT_FALSE(bench.emulator.hi_in_progress(1));
  EXPECT_DOUBLE_EQ(bench.emulator.joint(1).motor_counts(), 20000.0);
}

TEST(BarrettHandEmulator, WrongFirmwareVersionIsReported) {
  EmulatorBench bench;
  bench.emulator.set_firmware_version(2, 60);
  const auto replies = bench.exchange(13, {kVers});
  ASSERT_EQ(replies.size(), 1u);
  EXPECT_EQ(payload(replies[0]), (Bytes{0x80, 0x00, 60, 0x00}));
}

TEST(BarrettHandEmulator, BusOffEmulatorIsSilent) {
  EmulatorBench bench;
  bench.emulator.set_bus_off(true);
  EXPECT_TRUE(bench.exchange(11, {kStat}).empty());
  bench.emulator.set_bus_off(false);
  bench.bus.endpoint(1).inject_state(hal::CanBusState::bus_off);
  EXPECT_TRUE(bench.exchange(11, {kStat}).empty());
}

TEST(BarrettHandEmulator, BadFramesAreCountedAndIgnored) {
  EmulatorBench bench;
  bench.wake_all();
  EXPECT_TRUE(bench.exchange(11, {0x80 | kMv, 0x00, 0x01}).empty());    // SET with DLC 3
  EXPECT_TRUE(bench.exchange(11, {0x7F}).empty());                      // unknown property
  EXPECT_TRUE(bench.exchange(0x400 | (12 << 5) | 6, {kStat}).empty());  // from another puck
  EXPECT_EQ(bench.emulator.counters().frames_malformed, 2u);
  EXPECT_GE(bench.emulator.counters().frames_ignored, 1u);
  EXPECT_EQ(bench.exchange(11, {kStat}).size(), 1u);
}

}  // namespace

namespace {

class FingertipStop final : public sim::FingerContactHook {
 public:
  sim::FingerContact finger_contact(std::size_t finger,
                                    const sim::FingerLinkAngles& angles) noexcept override {
    sim::FingerContact contact;
    contact.fingertip_held = finger == 0 && angles.fingertip_rad >= 0.3;
    return contact;
  }
};

TEST(BarrettHandEmulator, TstopEndsAStalledMoveAfterTstopMilliseconds) {
  EmulatorBench bench;
  FingertipStop object;
  bench.emulator.set_contact_hook(&object);
  bench.wake_all();
  hi_duration(bench, 11, 0);
  bench.set_property(11, kE, 150000);
  bench.set_property(11, kMode, 5);
  // Reaching the object takes about 0.5 s (fingertip 0.3 rad = inner 0.9 rad).
  hal::TimeNs stalled_at = 0;
  while (bench.emulator.property(0, kMode) == 5 && bench.now < 5000 * kMs) {
    bench.run_for(kMs);
    if (stalled_at == 0 && bench.emulator.joint(0).velocity_counts_per_s() == 0.0) {
      stalled_at = bench.now;
    }
  }
  EXPECT_EQ(bench.emulator.property(0, kMode), 0);
  EXPECT_NEAR(static_cast<double>(bench.now - stalled_at) * 1e-9, 0.250, 0.003);
  EXPECT_EQ(bench.emulator.counters().stall_stops, 1u);
}

TEST(BarrettHandEmulator, TstopZeroKeepsTheMoveGoing) {
  EmulatorBench bench;
  FingertipStop object;
  bench.emulator.set_contact_hook(&object);
  bench.wake_all();
  hi_duration(bench, 11, 0);
  bench.set_property(11, 78, 0);  // TSTOP = 0, as streaming needs
  bench.set_property(11, kMode, 3);
  bench.set_property(11, kP, 150000);
  bench.run_for(3000 * kMs);
  EXPECT_EQ(bench.emulator.property(0, kMode), 3);
  EXPECT_EQ(bench.emulator.counters().stall_stops, 0u);
}

}  // namespace

namespace {

TEST(BarrettHandEmulatorFaults, ASlowPuckAnswersAfterItsDelayAndTheOthersAtOnce) {
  sim_test::EmulatorBench bench;
  bench.wake_all();
  bench.emulator.set_reply_delay(1, 5 * sim_test::kMs);  // F2
  bench.send(0x400, {5});                                // GET STAT to every puck
  std::vector<hal::CanFrame> replies = bench.run_for(sim_test::kMs);
  ASSERT_EQ(replies.size(), 3U);  // F1, F3, spread
  for (const hal::CanFrame& reply : replies) {
    EXPECT_NE(reply.id, 0x586U);
  }
  // The request was handled at the first 1 ms step: its reply is due 5 ms later.
  EXPECT_TRUE(bench.run_for(4 * sim_test::kMs).empty());
  replies = bench.run_for(sim_test::kMs);
  ASSERT_EQ(replies.size(), 1U);
  EXPECT_EQ(replies[0].id, 0x586U);
  // Delay 0 again: at once.
  bench.emulator.set_reply_delay(1, 0);
  EXPECT_EQ(bench.exchange(12, {5}).size(), 1U);
}

TEST(BarrettHandEmulatorFaults, AFullDelayLineDropsRepliesAndCountsThem) {
  sim_test::EmulatorBench bench;
  bench.wake_all();
  bench.emulator.set_reply_delay(0, 1000 * sim_test::kMs);
  for (std::size_t i = 0; i < sim::BarrettHandEmulator::kMaxDelayedReplies + 5; ++i) {
    bench.send(11, {5});
  }
  bench.run_for(sim_test::kMs);
  EXPECT_EQ(bench.emulator.counters().delayed_replies_dropped, 5U);
}

}  // namespace
