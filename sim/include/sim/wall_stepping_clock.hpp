// The realtime counterpart of DeviceSteppingClock: a hal::Clock for blocking
// configuration-time code (the Barrett driver's wake-up and HI, the Flock
// driver's start-up) that really waits, stepping the simulated devices at
// every tick of wall time while it does, so the devices answer during the
// wait. now_ns() may be read from any thread; sleep_until_ns() and
// step_devices() only from the one thread that owns the devices.
#pragma once

#include <array>
#include <cstddef>

#include "hal/clock.hpp"
#include "sim/stepped_device.hpp"

namespace sim {

class WallSteppingClock final : public hal::Clock {
 public:
  static constexpr std::size_t kMaxDevices = 8;

  explicit WallSteppingClock(hal::Clock& time, hal::TimeNs tick_ns = 1'000'000) noexcept
      : time_(time), tick_ns_(tick_ns) {}

  // Configuration time; returns false when full.
  bool add_device(SteppedDevice& device) noexcept;

  hal::TimeNs now_ns() const noexcept override { return time_.now_ns(); }

  // Waits (in ticks) until the deadline, stepping every device after each
  // tick; a deadline not after now still steps the devices once.
  hal::Status sleep_until_ns(hal::TimeNs deadline_ns) noexcept override;

  // Steps every device at the time now.
  void step_devices() noexcept;

 private:
  hal::Clock& time_;
  hal::TimeNs tick_ns_;
  std::array<SteppedDevice*, kMaxDevices> devices_{};
  std::size_t device_count_ = 0;
};

}  // namespace sim
