// RT half of the Barrett driver: exact frames for setpoints, feedback
// decoding, the reply watchdog, and no allocation on any of it.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "drivers/barrett/frame_codec.hpp"
#include "drivers/barrett/hand_link.hpp"
#include "fake_devices.hpp"
#include "test_support/allocation_counter.hpp"

namespace barrett = drivers::barrett;

namespace {

hal::CanFrame position_reply(std::uint8_t node, std::int32_t counts,
                             std::optional<std::int32_t> jp = std::nullopt) {
  hal::CanFrame frame;
  frame.id = barrett::id_from_node_to_group(node, barrett::kGroupPositionReply);
  frame.dlc = jp ? 6 : 3;
  barrett::encode_packed_position_field(counts, 0x80, frame.data.data());
  if (jp) {
    barrett::encode_packed_position_field(*jp, 0x80, frame.data.data() + 3);
  }
  return frame;
}

struct LinkFixture : ::testing::Test {
  test_fakes::SteppedClock clock;
  test_fakes::ScriptedCanBus bus{clock};
  barrett::PropertyTable table = barrett::property_table_for_version(175);
  barrett::HandLinkConfig config{};
};

}  // namespace

TEST_F(LinkFixture, RequestPositionsIsGetPToTheHandGroup) {
  barrett::HandLink link(bus, clock, table, config);
  ASSERT_EQ(link.request_positions(), hal::Status::ok);
  ASSERT_EQ(bus.sent().size(), 1u);
  EXPECT_EQ(bus.sent()[0].frame.id, 0x405u);
  EXPECT_EQ(bus.sent()[0].frame.dlc, 1);
  EXPECT_EQ(bus.sent()[0].frame.data[0], 48);
}

TEST_F(LinkFixture, JointTargetsBecomeOneSetPPerPuckInCounts) {
  barrett::HandLink link(bus, clock, table, config);
  barrett::HandJointTargets targets;
  targets.finger_inner_rad = {0.0, 1.0, 140.0 * std::numbers::pi / 180.0};
  targets.spread_rad = std::numbers::pi;
  ASSERT_EQ(link.send_joint_targets(targets), hal::Status::ok);
  ASSERT_EQ(bus.sent().size(), 4u);
  const std::array<std::int32_t, 4> expected{0, 81487, 199111, 35840};
  for (std::size_t i = 0; i < 4; ++i) {
    const hal::CanFrame& frame = bus.sent()[i].frame;
    EXPECT_EQ(frame.id, 11u + i);
    ASSERT_EQ(frame.dlc, 6);
    EXPECT_EQ(frame.data[0], 0xB0);
    const std::int32_t counts =
        static_cast<std::int32_t>(static_cast<std::uint32_t>(frame.data[2]) |
                                  (static_cast<std::uint32_t>(frame.data[3]) << 8) |
                                  (static_cast<std::uint32_t>(frame.data[4]) << 16) |
                                  (static_cast<std::uint32_t>(frame.data[5]) << 24));
    EXPECT_EQ(counts, expected[i]) << "puck " << i;
  }
}

TEST_F(LinkFixture, TorquesArePackedBySlotFromPidx) {
  config.pidx = {3, 4, 1, 2};  // BHand API order
  barrett::HandLink link(bus, clock, table, config);
  // 1 N·m at F1: 1 * 20000 / 125 = 160 units in slot 3.
  ASSERT_EQ(link.send_joint_torques({1.0, 0.0, 0.0, 0.0}), hal::Status::ok);
  const auto slots = barrett::decode_packed_torque(bus.sent()[0].frame);
  ASSERT_TRUE(slots.has_value());
  EXPECT_EQ((*slots)[2], 160);
  EXPECT_EQ((*slots)[0], 0);
  EXPECT_EQ(bus.sent()[0].frame.id, 0x405u);
}

TEST_F(LinkFixture, StopAndHoldSetTheModeOfTheWholeHand) {
  barrett::HandLink link(bus, clock, table, config);
  ASSERT_EQ(link.send_stop(), hal::Status::ok);
  ASSERT_EQ(link.send_hold(), hal::Status::ok);
  const hal::CanFrame& stop = bus.sent()[0].frame;
  const hal::CanFrame& hold = bus.sent()[1].frame;
  EXPECT_EQ(stop.id, 0x405u);
  EXPECT_EQ(stop.data[0], 0x88);
  EXPECT_EQ(stop.data[2], 0);
  EXPECT_EQ(hold.data[0], 0x88);
  EXPECT_EQ(hold.data[2], 3);
}

TEST_F(LinkFixture, FeedbackDecodesPositionsJointEncoderAndStrain) {
  barrett::HandLink link(bus, clock, table, config);
  bus.reply(position_reply(11, 199111), 0);
  bus.reply(position_reply(12, -5000), 0);
  bus.reply(position_reply(13, 150000, 40000), 0);  // P/JP = 3.75: broken away
  bus.reply(position_reply(14, 35840), 0);
  bus.reply(barrett::encode_set(0x566, 25, 2100, barrett::ValueWidth::bits16), 0);
  EXPECT_EQ(link.poll(), 5u);
  EXPECT_EQ(link.feedback(barrett::Puck::f1).motor_counts, 199111);
  EXPECT_EQ(link.feedback(barrett::Puck::f2).motor_counts, -5000);
  EXPECT_EQ(link.feedback(barrett::Puck::f1).strain, 2100);
  const barrett::HandJointState state = link.joint_state();
  EXPECT_NEAR(state.fingers[0].inner_rad, 140.0 * std::numbers::pi / 180.0, 1e-4);
  EXPECT_NEAR(state.fingers[0].fingertip_rad, state.fingers[0].inner_rad / 3.0, 1e-12);
  EXPECT_LT(state.fingers[1].inner_rad, 0.0);
  EXPECT_TRUE(state.fingers[2].broken_away);
  EXPECT_NEAR(state.fingers[2].inner_rad, 40000 * 2 * std::numbers::pi / (4096.0 * 50), 1e-12);
  EXPECT_NEAR(state.spread_rad, std::numbers::pi, 1e-4);
  EXPECT_EQ(link.counters().position_replies, 4u);
  EXPECT_EQ(link.counters().strain_replies, 1u);
}

TEST_F(LinkFixture, UnexpectedFramesAreCountedAndIgnored) {
  barrett::HandLink link(bus, clock, table, config);
  bus.reply(position_reply(9, 100), 0);  // a node that is not a hand puck
  hal::CanFrame junk;
  junk.id = 0x123;
  junk.dlc = 8;
  bus.reply(junk, 0);
  bus.reply(position_reply(11, 42), 0);
  EXPECT_EQ(link.poll(), 3u);
  EXPECT_EQ(link.counters().unexpected_frames, 2u);
  EXPECT_EQ(link.feedback(barrett::Puck::f1).motor_counts, 42);
}

TEST_F(LinkFixture, WatchdogFlagsAPuckWhoseReplyIsLate) {
  barrett::HandLink link(bus, clock, table, config);
  ASSERT_EQ(link.request_positions(), hal::Status::ok);
  bus.reply(position_reply(11, 1), 1'000'000);
  bus.reply(position_reply(12, 1), 1'000'000);
  bus.reply(position_reply(13, 1), 1'000'000);
  clock.advance_ns(2'000'000);
  link.poll();
  EXPECT_FALSE(link.check_faults().any());
  clock.advance_ns(9'000'000);  // 11 ms after the request, deadline 10 ms
  const barrett::HandFaults faults = link.check_faults();
  EXPECT_TRUE(faults.reply_overdue[3]);
  EXPECT_FALSE(faults.reply_overdue[0]);
  EXPECT_EQ(link.counters().reply_timeouts, 1u);
  (void)link.check_faults();
  EXPECT_EQ(link.counters().reply_timeouts, 1u) << "counted once per episode";
}

TEST_F(LinkFixture, BusOffIsAFault) {
  barrett::HandLink link(bus, clock, table, config);
  bus.set_state(hal::CanBusState::bus_off);
  EXPECT_TRUE(link.check_faults().bus_off);
  EXPECT_EQ(link.send_stop(), hal::Status::bus_off);
  EXPECT_EQ(link.counters().send_failures, 1u);
}

TEST_F(LinkFixture, TheCyclePathAllocatesNothing) {
  barrett::HandLink link(bus, clock, table, config);
  // Warm the fake bus's own containers so only the link is measured.
  for (int i = 0; i < 64; ++i) {
    bus.reply(position_reply(11, i), 0);
  }
  link.poll();
  bus.clear_sent();
  bus.reserve_sent(64);
  std::uint64_t allocations = 0;
  {
    test_support::AllocationScope scope;
    for (int cycle = 0; cycle < 3; ++cycle) {
      (void)link.poll();
      (void)link.check_faults();
      (void)link.joint_state();
      (void)link.request_positions();
      (void)link.send_joint_targets({});
      (void)link.send_joint_torques({0.1, 0.2, 0.3, 0.4});
    }
    allocations = scope.allocations();
  }
  EXPECT_EQ(allocations, 0u);
}
