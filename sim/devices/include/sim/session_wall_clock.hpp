// The time line of a realtime handsim session: another hal::Clock (the real
// monotonic PosixClock) counted from the session's start, so a realtime run
// has the same time origin as a lockstep one (devices power up at 0, the loop
// arms at the same offset) while every wait is a real one. Thread-safe: any
// number of threads may read and sleep on it.
#pragma once

#include "hal/clock.hpp"

namespace sim {

class SessionWallClock final : public hal::Clock {
 public:
  // Time 0 is now on `base`.
  explicit SessionWallClock(hal::Clock& base) noexcept : base_(base), origin_ns_(base.now_ns()) {}

  hal::TimeNs now_ns() const noexcept override { return base_.now_ns() - origin_ns_; }
  // Time 0 is now again (configuration time, before anyone sleeps on it).
  void restart() noexcept { origin_ns_ = base_.now_ns(); }
  hal::Status sleep_until_ns(hal::TimeNs deadline_ns) noexcept override {
    return base_.sleep_until_ns(deadline_ns + origin_ns_);
  }

 private:
  hal::Clock& base_;
  hal::TimeNs origin_ns_;
};

}  // namespace sim
