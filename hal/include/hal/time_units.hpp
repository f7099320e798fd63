// Seconds <-> hal::TimeNs, the one conversion every layer uses (SI seconds in
// configuration, nanoseconds on the clocks). \note real-time safe
#pragma once

#include <cmath>

#include "hal/clock.hpp"

namespace hal {

inline TimeNs seconds_to_ns(double seconds) noexcept {
  return static_cast<TimeNs>(std::llround(seconds * 1e9));
}

inline double ns_to_seconds(TimeNs nanoseconds) noexcept {
  return static_cast<double>(nanoseconds) * 1e-9;
}

}  // namespace hal
