// The planner's only time source: handed in by the caller, so there are no
// hidden clocks and tests can drive time by hand. The firmware adapts its
// hal::Clock; the tool uses std::chrono::steady_clock.
#pragma once

#include <cstdint>

namespace planner {

class MonotonicClock {
 public:
  virtual ~MonotonicClock() = default;
  // Nanoseconds on a monotonic time line with an arbitrary origin.
  // \note real-time safe
  virtual std::int64_t now_ns() const noexcept = 0;
};

}  // namespace planner
