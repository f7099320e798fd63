// A host endpoint and the puck emulator on one virtual bus, stepped in
// lockstep at 1 ms, for the emulator tests.
#pragma once

#include <cstdint>
#include <initializer_list>
#include <memory>
#include <vector>

#include "hal/can_bus.hpp"
#include "sim/barrett_hand_emulator.hpp"
#include "sim/virtual_can_bus.hpp"
#include "test_support/test_time.hpp"

namespace sim_test {

using test_support::kMs;

inline std::vector<std::uint8_t> payload(const hal::CanFrame& frame) {
  return {frame.data.begin(), frame.data.begin() + frame.dlc};
}

class EmulatorBench {
 public:
  explicit EmulatorBench(const sim::BarrettEmulatorConfig& config = {})
      : emulator(bus.endpoint(1), config) {}

  void send(std::uint32_t id, std::initializer_list<std::uint8_t> bytes) {
    hal::CanFrame frame;
    frame.id = id;
    frame.dlc = static_cast<std::uint8_t>(bytes.size());
    std::copy(bytes.begin(), bytes.end(), frame.data.begin());
    host().send(frame, now);
  }

  // Advances simulated time by duration in 1 ms steps; returns every frame
  // the host received meanwhile.
  std::vector<hal::CanFrame> run_for(hal::TimeNs duration) {
    std::vector<hal::CanFrame> received;
    const hal::TimeNs end = now + duration;
    do {
      now += kMs;
      emulator.step(now);
      hal::CanFrame frame;
      while (host().receive(frame) == hal::Status::ok) {
        received.push_back(frame);
      }
    } while (now < end);
    return received;
  }

  std::vector<hal::CanFrame> exchange(std::uint32_t id, std::initializer_list<std::uint8_t> bytes) {
    send(id, bytes);
    return run_for(kMs);
  }

  void set_property(std::uint32_t id, std::uint8_t property, std::int32_t value) {
    const auto bits = static_cast<std::uint32_t>(value);
    send(id, {static_cast<std::uint8_t>(0x80 | property), 0, static_cast<std::uint8_t>(bits),
              static_cast<std::uint8_t>(bits >> 8), static_cast<std::uint8_t>(bits >> 16),
              static_cast<std::uint8_t>(bits >> 24)});
    run_for(kMs);
  }

  void wake_all() {
    send(0x400, {0x85, 0x00, 0x02, 0x00});
    run_for(kMs);
  }

  hal::CanBus& host() { return bus.endpoint(0); }

  sim::VirtualCanBus bus{2};
  sim::BarrettHandEmulator emulator;
  hal::TimeNs now = 0;
};

}  // namespace sim_test
