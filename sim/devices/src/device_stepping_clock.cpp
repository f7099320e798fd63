// Sleeping moves (or waits on) time and steps the devices; see the header.
#include "sim/device_stepping_clock.hpp"

#include <algorithm>

namespace sim {

bool SteppingClock::add_device(SteppedDevice& device) noexcept {
  if (device_count_ == devices_.size()) {
    return false;
  }
  devices_[device_count_++] = &device;
  return true;
}

void SteppingClock::step_devices() noexcept {
  const hal::TimeNs now = time_.now_ns();
  for (std::size_t i = 0; i < device_count_; ++i) {
    devices_[i]->step(now);
  }
}

hal::Status SteppingClock::sleep_until_ns(hal::TimeNs deadline_ns) noexcept {
  if (deadline_ns <= time_.now_ns()) {
    step_devices();
    return hal::Status::ok;
  }
  while (time_.now_ns() < deadline_ns) {
    const hal::TimeNs next_tick = (time_.now_ns() / tick_ns_ + 1) * tick_ns_;
    const hal::TimeNs until_ns = std::min(next_tick, deadline_ns);
    if (simulated_ != nullptr) {
      simulated_->advance_to_ns(until_ns);
    } else if (const hal::Status status = time_.sleep_until_ns(until_ns);
               status != hal::Status::ok) {
      return status;
    }
    step_devices();
  }
  return hal::Status::ok;
}

}  // namespace sim
