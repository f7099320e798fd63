// Port to the wrist tracker, as the RT loop sees it. Implemented by the
// FlockWristTracker adapter (serial port + Flock of Birds parser) and by test
// doubles; called from the RT loop only.
#pragma once

#include <cstdint>

#include "hal/status.hpp"
#include "hal/wrist_sample.hpp"

namespace firmware {

struct TrackerCounters {
  std::uint64_t samples = 0;         // complete records decoded
  std::uint64_t rejected_bytes = 0;  // bytes dropped by the parser (noise, truncated records)
  std::uint64_t out_of_range = 0;    // samples flagged out of range by the device
};

class WristTracker {
 public:
  virtual ~WristTracker() = default;

  // Drains every pending byte without blocking. ok: newest holds a sample
  // newer than the previous ok poll; would_block: nothing new; closed or
  // io_error: the device is gone (the watchdog treats it as silence).
  // \note real-time safe
  virtual hal::Status poll(hal::WristSample& newest) noexcept = 0;

  // \note real-time safe
  virtual TrackerCounters counters() const noexcept = 0;
};

}  // namespace firmware
