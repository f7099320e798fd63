// SocketCAN backend. Error-frame decoding is tested everywhere; the socket
// tests need a kernel with AF_CAN and a vcan0 interface, and skip saying so
// otherwise (the HIL tests run them in qemu with vcan).
#include "drivers/linux/socketcan_bus.hpp"

#include <gtest/gtest.h>
#include <linux/can/error.h>

#include <string>

#include "drivers/linux/posix_clock.hpp"
#include "drivers/linux/socketcan_error_frames.hpp"

namespace {

std::array<std::uint8_t, 8> crtl_detail(std::uint8_t detail) {
  std::array<std::uint8_t, 8> data{};
  data[1] = detail;
  return data;
}

}  // namespace

TEST(SocketCanErrorFrames, ControllerPassiveAndBusOffChangeTheState) {
  hal::CanCounters counters;
  hal::CanBusState state = hal::CanBusState::error_active;
  state = drivers::apply_can_error_frame(CAN_ERR_CRTL, crtl_detail(CAN_ERR_CRTL_TX_WARNING), state,
                                         counters);
  EXPECT_EQ(state, hal::CanBusState::error_warning);
  state = drivers::apply_can_error_frame(CAN_ERR_CRTL, crtl_detail(CAN_ERR_CRTL_RX_PASSIVE), state,
                                         counters);
  EXPECT_EQ(state, hal::CanBusState::error_passive);
  EXPECT_EQ(counters.error_passive_events, 1u);
  state = drivers::apply_can_error_frame(CAN_ERR_BUSOFF, {}, state, counters);
  EXPECT_EQ(state, hal::CanBusState::bus_off);
  EXPECT_EQ(counters.bus_off_events, 1u);
  state = drivers::apply_can_error_frame(CAN_ERR_RESTARTED, {}, state, counters);
  EXPECT_EQ(state, hal::CanBusState::error_active);
  EXPECT_EQ(counters.error_frames, 4u);
  EXPECT_EQ(counters.controller_problems, 2u);
}

TEST(SocketCanErrorFrames, BusOffIsLatchedUntilTheControllerRestarts) {
  // Found by can_error_frame_fuzz: a controller state report while bus-off
  // (passive, or back to active) brought the bus back without a restart.
  hal::CanCounters counters;
  hal::CanBusState state = hal::CanBusState::bus_off;
  state = drivers::apply_can_error_frame(CAN_ERR_CRTL, crtl_detail(CAN_ERR_CRTL_TX_PASSIVE), state,
                                         counters);
  EXPECT_EQ(state, hal::CanBusState::bus_off);
  state = drivers::apply_can_error_frame(CAN_ERR_CRTL, crtl_detail(0x40 /* CAN_ERR_CRTL_ACTIVE */),
                                         state, counters);
  EXPECT_EQ(state, hal::CanBusState::bus_off);
  EXPECT_EQ(counters.error_passive_events, 0u);
  EXPECT_EQ(counters.controller_problems, 2u);
  state = drivers::apply_can_error_frame(CAN_ERR_RESTARTED, {}, state, counters);
  EXPECT_EQ(state, hal::CanBusState::error_active);
}

TEST(SocketCanErrorFrames, ProtocolAckAndOverflowAreCounted) {
  hal::CanCounters counters;
  hal::CanBusState state = hal::CanBusState::error_active;
  state = drivers::apply_can_error_frame(CAN_ERR_PROT | CAN_ERR_ACK, {}, state, counters);
  state = drivers::apply_can_error_frame(CAN_ERR_CRTL, crtl_detail(CAN_ERR_CRTL_RX_OVERFLOW), state,
                                         counters);
  EXPECT_EQ(state, hal::CanBusState::error_active);
  EXPECT_EQ(counters.protocol_violations, 1u);
  EXPECT_EQ(counters.ack_errors, 1u);
  EXPECT_EQ(counters.rx_overflows, 1u);
}

TEST(SocketCanBus, OpeningFailsWithAMessageNamingTheProblem) {
  drivers::PosixClock clock;
  drivers::SocketCanBus bus(clock);
  std::string error;
  const hal::Status status = bus.open("nosuchcan9", error);
  EXPECT_NE(status, hal::Status::ok);
  EXPECT_FALSE(bus.is_open());
  // Either the kernel has no CAN at all, or the interface is named.
  const bool no_can = error.find("no SocketCAN support") != std::string::npos;
  const bool named = error.find("'nosuchcan9' does not exist") != std::string::npos;
  EXPECT_TRUE(no_can || named) << error;
  hal::CanFrame frame;
  EXPECT_EQ(bus.receive(frame), hal::Status::closed);
  EXPECT_EQ(bus.send(frame, 0), hal::Status::closed);
}

TEST(SocketCanBus, RejectsAnOverlongInterfaceName) {
  drivers::PosixClock clock;
  drivers::SocketCanBus bus(clock);
  std::string error;
  EXPECT_EQ(bus.open("an_interface_name_too_long", error), hal::Status::invalid_argument);
  EXPECT_NE(error.find("longer than"), std::string::npos) << error;
}

TEST(SocketCanBus, LoopsAFrameBackOnVcan0) {
  drivers::PosixClock clock;
  drivers::SocketCanBus sender(clock);
  drivers::SocketCanBus receiver(clock);
  std::string error;
  if (sender.open("vcan0", error) != hal::Status::ok) {
    GTEST_SKIP() << "needs a kernel with AF_CAN and an up vcan0 (the HIL tests provide it): "
                 << error;
  }
  ASSERT_EQ(receiver.open("vcan0", error), hal::Status::ok) << error;
  const std::array<hal::CanFilter, 1> only_hand{{{0x405, 0x7FF, false}}};
  ASSERT_EQ(receiver.set_filters(only_hand), hal::Status::ok);
  hal::CanFrame other;
  other.id = 0x00B;
  other.dlc = 1;
  ASSERT_EQ(sender.send(other, clock.now_ns()), hal::Status::ok);
  hal::CanFrame sent;
  sent.id = 0x405;
  sent.dlc = 4;
  sent.data = {0x85, 0x00, 0x02, 0x00};
  ASSERT_EQ(sender.send(sent, clock.now_ns()), hal::Status::ok);
  hal::CanFrame got;
  hal::Status status = hal::Status::would_block;
  const hal::TimeNs deadline_ns = clock.now_ns() + 1'000'000'000;
  while (status == hal::Status::would_block && clock.now_ns() < deadline_ns) {
    status = receiver.receive(got);
  }
  ASSERT_EQ(status, hal::Status::ok);
  EXPECT_EQ(got.id, 0x405u) << "the kernel filter dropped 0x00B";
  EXPECT_EQ(got.dlc, 4);
  EXPECT_EQ(got.data[0], 0x85);
  EXPECT_EQ(receiver.receive(got), hal::Status::would_block);
}
