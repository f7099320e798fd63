// The virtual bus with sender and receiver on two threads: nothing lost
// beyond counted overflows, order kept.
#include <gtest/gtest.h>

#include <thread>

#include "sim/virtual_can_bus.hpp"

namespace {

TEST(VirtualCanBusThreads, CrossThreadDeliveryKeepsOrderAndCountsEveryFrame) {
  sim::VirtualCanBus bus(2, 128);
  constexpr std::uint32_t kFrames = 200000;
  std::thread sender([&] {
    hal::CanFrame frame;
    frame.extended = true;
    frame.dlc = 0;
    for (std::uint32_t i = 0; i < kFrames; ++i) {
      frame.id = i;
      bus.endpoint(0).send(frame, 0);
    }
  });
  std::uint32_t received_count = 0;
  std::int64_t last_id = -1;
  bool in_order = true;
  hal::CanFrame frame;
  for (;;) {
    if (bus.endpoint(1).receive(frame) == hal::Status::ok) {
      in_order = in_order && static_cast<std::int64_t>(frame.id) > last_id;
      last_id = frame.id;
      ++received_count;
      continue;
    }
    if (received_count + bus.endpoint(1).counters().rx_overflows == kFrames) {
      break;
    }
    std::this_thread::yield();
  }
  sender.join();
  EXPECT_TRUE(in_order);
  EXPECT_GT(received_count, 0u);
  EXPECT_EQ(received_count + bus.endpoint(1).counters().rx_overflows, kFrames);
}

}  // namespace
