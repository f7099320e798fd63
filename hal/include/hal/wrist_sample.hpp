// One tracker reading of the wrist, already in SI units, in the tracker's own
// frame (X_TrackerSensor). The firmware maps it into the object frame.
#pragma once

#include <array>
#include <cstdint>

#include "hal/clock.hpp"

namespace hal {

enum class WristSampleStatus : std::uint8_t { valid, out_of_range, stale };

struct WristSample {
  TimeNs time_ns = 0;
  std::array<double, 3> position_m{};
  // Row-major rotation matrix of the sensor frame in the tracker frame.
  std::array<double, 9> rotation{1, 0, 0, 0, 1, 0, 0, 0, 1};
  WristSampleStatus status = WristSampleStatus::valid;
};

}  // namespace hal
