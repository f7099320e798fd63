// WristTracker over the Flock of Birds driver (hal::SerialPort + the
// drivers' record parser, drivers::flock::FlockTracker). The tracker must be
// started (FlockTracker::start) before the loop arms.
#pragma once

#include <cstdint>

#include "drivers/flock/flock_tracker.hpp"
#include "firmware/ports/wrist_tracker.hpp"

namespace firmware {

class FlockWristTracker final : public WristTracker {
 public:
  explicit FlockWristTracker(drivers::flock::FlockTracker& tracker) noexcept : tracker_(tracker) {}

  hal::Status poll(hal::WristSample& newest) noexcept override {
    const hal::Status status = tracker_.poll(newest);
    if (status == hal::Status::ok && newest.status == hal::WristSampleStatus::out_of_range) {
      ++out_of_range_;
    }
    return status;
  }

  TrackerCounters counters() const noexcept override {
    const drivers::flock::TrackerCounters driver = tracker_.counters();
    return {driver.parser.records, driver.parser.bytes_dropped, out_of_range_};
  }

 private:
  drivers::flock::FlockTracker& tracker_;
  std::uint64_t out_of_range_ = 0;
};

}  // namespace firmware
