// A hal::Clock for running blocking configuration-time code (the Barrett
// driver's wake-up and HI, the Flock driver's start-up) in lockstep on one
// thread: every sleep_until_ns() moves the simulated time to the deadline in
// ticks and steps the devices at each tick, so the code under test sees the
// devices answer while it waits, deterministically and faster than real time.
#pragma once

#include <array>
#include <cstddef>

#include "hal/clock.hpp"
#include "sim/simulated_clock.hpp"
#include "sim/stepped_device.hpp"

namespace sim {

class DeviceSteppingClock final : public hal::Clock {
 public:
  static constexpr std::size_t kMaxDevices = 8;

  // time: the simulated time line (advanced here); tick_ns: device step.
  explicit DeviceSteppingClock(SimulatedClock& time, hal::TimeNs tick_ns = 1'000'000) noexcept
      : time_(time), tick_ns_(tick_ns) {}

  // Configuration time; returns false when full.
  bool add_device(SteppedDevice& device) noexcept;

  hal::TimeNs now_ns() const noexcept override { return time_.now_ns(); }

  // Advances to the deadline, stepping every device at each tick boundary and
  // at the deadline itself. A deadline not after now still steps the devices
  // once, so a busy-polling caller cannot spin without the devices running.
  hal::Status sleep_until_ns(hal::TimeNs deadline_ns) noexcept override;

  void step_devices() noexcept;

 private:
  SimulatedClock& time_;
  hal::TimeNs tick_ns_;
  std::array<SteppedDevice*, kMaxDevices> devices_{};
  std::size_t device_count_ = 0;
};

}  // namespace sim
