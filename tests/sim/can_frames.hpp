// A CAN frame from an ID and its data bytes, for the sim tests and bench.
#pragma once

#include <algorithm>
#include <cstdint>
#include <initializer_list>

#include "hal/can_bus.hpp"

namespace sim_test {

inline hal::CanFrame frame(std::uint32_t id, std::initializer_list<std::uint8_t> bytes) {
  hal::CanFrame f;
  f.id = id;
  f.dlc = static_cast<std::uint8_t>(bytes.size());
  std::copy(bytes.begin(), bytes.end(), f.data.begin());
  return f;
}

}  // namespace sim_test
