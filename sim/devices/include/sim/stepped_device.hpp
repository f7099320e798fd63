// A simulated device the lockstep runner steps: it catches up to now_ns
// (dynamics, received commands, due output) and returns without blocking.
#pragma once

#include "hal/clock.hpp"

namespace sim {

class SteppedDevice {
 public:
  virtual ~SteppedDevice() = default;
  // \note allocation-free, non-blocking; one thread
  virtual void step(hal::TimeNs now_ns) noexcept = 0;
};

}  // namespace sim
