// Monotonic time source for the whole controller. The simulator replaces it
// with a stepped clock so the RT loop can run in lockstep (DESIGN.md §4).
#pragma once

#include <cstdint>

#include "hal/status.hpp"

namespace hal {

// Nanoseconds on a monotonic time line with an arbitrary origin.
using TimeNs = std::int64_t;

constexpr TimeNs kNanosecondsPerSecond = 1'000'000'000;

class Clock {
 public:
  virtual ~Clock() = default;

  // \note real-time safe
  virtual TimeNs now_ns() const noexcept = 0;

  // Blocks until the absolute deadline. Returns ok, or io_error if the wait
  // failed. A deadline in the past returns at once.
  // \note real-time safe (the only blocking call the RT loop makes)
  virtual Status sleep_until_ns(TimeNs deadline_ns) noexcept = 0;
};

}  // namespace hal
