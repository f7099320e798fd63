// hal::Clock on CLOCK_MONOTONIC with absolute-deadline sleeps.
#pragma once

#include "hal/clock.hpp"

namespace drivers {

class PosixClock final : public hal::Clock {
 public:
  hal::TimeNs now_ns() const noexcept override;
  hal::Status sleep_until_ns(hal::TimeNs deadline_ns) noexcept override;
};

}  // namespace drivers
