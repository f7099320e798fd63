// The one stepping clock: a hal::Clock for blocking configuration-time code
// (the Barrett driver's wake-up and HI, the Flock driver's start-up) whose
// sleeps step the simulated devices at every tick, so the code under test
// sees the devices answer while it waits. Two time lines:
//  - simulated (lockstep): sleeping moves a SimulatedClock to the deadline in
//    ticks, deterministically and faster than real time;
//  - real (realtime sessions): sleeping really waits on another clock, tick
//    by tick.
// now_ns() may be read from any thread; sleep_until_ns() and step_devices()
// only from the one thread that owns the devices.
#pragma once

#include <array>
#include <cstddef>

#include "hal/clock.hpp"
#include "sim/simulated_clock.hpp"
#include "sim/stepped_device.hpp"

namespace sim {

struct RealTime {};
inline constexpr RealTime kRealTime{};

class SteppingClock final : public hal::Clock {
 public:
  static constexpr std::size_t kMaxDevices = 8;

  // Simulated time: `time` is advanced here.
  explicit SteppingClock(SimulatedClock& time, hal::TimeNs tick_ns = 1'000'000) noexcept
      : time_(time), simulated_(&time), tick_ns_(tick_ns) {}
  // Real time: sleeps wait on `time`.
  SteppingClock(hal::Clock& time, RealTime /*tag*/, hal::TimeNs tick_ns = 1'000'000) noexcept
      : time_(time), tick_ns_(tick_ns) {}

  // Configuration time; returns false when full.
  bool add_device(SteppedDevice& device) noexcept;

  hal::TimeNs now_ns() const noexcept override { return time_.now_ns(); }

  // Moves (or waits) to the deadline, stepping every device at each tick
  // boundary and at the deadline itself. A deadline not after now still
  // steps the devices once, so a busy-polling caller cannot spin without the
  // devices running.
  hal::Status sleep_until_ns(hal::TimeNs deadline_ns) noexcept override;

  // Steps every device at the time now.
  void step_devices() noexcept;

 private:
  hal::Clock& time_;
  SimulatedClock* simulated_ = nullptr;  // null: real time
  hal::TimeNs tick_ns_;
  std::array<SteppedDevice*, kMaxDevices> devices_{};
  std::size_t device_count_ = 0;
};

// The lockstep name the tests and the drivers' integration benches use.
using DeviceSteppingClock = SteppingClock;

}  // namespace sim
