// In-process CAN bus: delivery, order, filters, overflow and injected faults.
#include "sim/virtual_can_bus.hpp"

#include <gtest/gtest.h>

#include "test_support/allocation_counter.hpp"

namespace {

hal::CanFrame frame_with(std::uint32_t id, std::uint8_t first_byte = 0) {
  hal::CanFrame frame;
  frame.id = id;
  frame.dlc = 1;
  frame.data[0] = first_byte;
  return frame;
}

TEST(VirtualCanBus, FrameReachesEveryOtherEndpointButNotTheSender) {
  sim::VirtualCanBus bus(3);
  ASSERT_EQ(bus.endpoint(0).send(frame_with(0x11, 7), 0), hal::Status::ok);
  hal::CanFrame received;
  for (std::size_t i : {1u, 2u}) {
    ASSERT_EQ(bus.endpoint(i).receive(received), hal::Status::ok);
    EXPECT_EQ(received.id, 0x11u);
    EXPECT_EQ(received.data[0], 7);
    EXPECT_EQ(bus.endpoint(i).receive(received), hal::Status::would_block);
  }
  EXPECT_EQ(bus.endpoint(0).receive(received), hal::Status::would_block);
  EXPECT_EQ(bus.endpoint(0).counters().frames_tx, 1u);
  EXPECT_EQ(bus.endpoint(1).counters().frames_rx, 1u);
}

TEST(VirtualCanBus, ReceiveOwnDeliversToTheSenderToo) {
  sim::VirtualCanBus bus(2);
  bus.endpoint(0).set_receive_own(true);
  bus.endpoint(0).send(frame_with(0x22), 0);
  hal::CanFrame received;
  EXPECT_EQ(bus.endpoint(0).receive(received), hal::Status::ok);
}

TEST(VirtualCanBus, FramesFromSeveralSendersArriveInSendOrder) {
  sim::VirtualCanBus bus(3);
  bus.endpoint(0).send(frame_with(1), 0);
  bus.endpoint(1).send(frame_with(2), 0);
  bus.endpoint(0).send(frame_with(3), 0);
  bus.endpoint(1).send(frame_with(4), 0);
  hal::CanFrame received;
  for (std::uint32_t expected = 1; expected <= 4; ++expected) {
    ASSERT_EQ(bus.endpoint(2).receive(received), hal::Status::ok);
    EXPECT_EQ(received.id, expected);
  }
}

TEST(VirtualCanBus, FiltersSelectByMaskAndInvert) {
  sim::VirtualCanBus bus(2);
  // libbarrett's filter: everything not sent by node 0 (FROM bits 0x3E0).
  const hal::CanFilter not_from_host{0, 0x3E0, true};
  ASSERT_EQ(bus.endpoint(1).set_filters({&not_from_host, 1}), hal::Status::ok);
  bus.endpoint(0).send(frame_with(0x00B), 0);  // host to F1: filtered out
  bus.endpoint(0).send(frame_with(0x566), 0);  // F1 to group 6: kept
  hal::CanFrame received;
  ASSERT_EQ(bus.endpoint(1).receive(received), hal::Status::ok);
  EXPECT_EQ(received.id, 0x566u);
  EXPECT_EQ(bus.endpoint(1).receive(received), hal::Status::would_block);
}

TEST(VirtualCanBus, FullQueueDropsAndCountsOverflow) {
  sim::VirtualCanBus bus(2, 4);
  for (std::uint32_t i = 0; i < 6; ++i) {
    EXPECT_EQ(bus.endpoint(0).send(frame_with(i), 0), hal::Status::ok);
  }
  EXPECT_EQ(bus.endpoint(1).counters().rx_overflows, 2u);
  hal::CanFrame received;
  int count = 0;
  while (bus.endpoint(1).receive(received) == hal::Status::ok) {
    EXPECT_EQ(received.id, static_cast<std::uint32_t>(count));
    ++count;
  }
  EXPECT_EQ(count, 4);
}

TEST(VirtualCanBus, BusOffEndpointNeitherSendsNorReceives) {
  sim::VirtualCanBus bus(2);
  bus.endpoint(1).inject_state(hal::CanBusState::bus_off);
  EXPECT_EQ(bus.endpoint(1).state(), hal::CanBusState::bus_off);
  EXPECT_EQ(bus.endpoint(1).counters().bus_off_events, 1u);
  EXPECT_EQ(bus.endpoint(1).send(frame_with(1), 0), hal::Status::bus_off);
  EXPECT_EQ(bus.endpoint(1).counters().tx_dropped, 1u);
  bus.endpoint(0).send(frame_with(2), 0);
  hal::CanFrame received;
  EXPECT_EQ(bus.endpoint(1).receive(received), hal::Status::would_block);
  bus.endpoint(1).inject_state(hal::CanBusState::error_active);
  bus.endpoint(0).send(frame_with(3), 0);
  ASSERT_EQ(bus.endpoint(1).receive(received), hal::Status::ok);
  EXPECT_EQ(received.id, 3u);
}

TEST(VirtualCanBus, ErrorPassiveStillDeliversAndIsCounted) {
  sim::VirtualCanBus bus(2);
  bus.endpoint(0).inject_state(hal::CanBusState::error_passive);
  EXPECT_EQ(bus.endpoint(0).counters().error_passive_events, 1u);
  EXPECT_EQ(bus.endpoint(0).send(frame_with(5), 0), hal::Status::ok);
  hal::CanFrame received;
  EXPECT_EQ(bus.endpoint(1).receive(received), hal::Status::ok);
}

TEST(VirtualCanBus, InvalidFramesAreRefused) {
  sim::VirtualCanBus bus(2);
  hal::CanFrame frame = frame_with(0x800);  // too big for an 11-bit ID
  EXPECT_EQ(bus.endpoint(0).send(frame, 0), hal::Status::invalid_argument);
  frame.id = 1;
  frame.dlc = 9;
  EXPECT_EQ(bus.endpoint(0).send(frame, 0), hal::Status::invalid_argument);
  frame.dlc = 8;
  frame.extended = true;
  frame.id = 0x1FFFFFFF;
  EXPECT_EQ(bus.endpoint(0).send(frame, 0), hal::Status::ok);
}

TEST(VirtualCanBus, SendAndReceiveAllocateNothing) {
  sim::VirtualCanBus bus(3, 64);
  hal::CanFrame received;
  test_support::AllocationScope scope;
  for (int i = 0; i < 1000; ++i) {
    bus.endpoint(0).send(frame_with(static_cast<std::uint32_t>(i & 0x7FF)), 0);
    while (bus.endpoint(1).receive(received) == hal::Status::ok) {
    }
    while (bus.endpoint(2).receive(received) == hal::Status::ok) {
    }
  }
  EXPECT_EQ(scope.allocations(), 0u);
}

}  // namespace
