// Decoding of SocketCAN error frames (linux/can/error.h) into bus state and
// counters. Separate from the socket so it can be tested without AF_CAN.
#pragma once

#include <array>
#include <cstdint>

#include "hal/can_bus.hpp"

namespace drivers {

// Applies one error frame (its can_id without CAN_ERR_FLAG, and its 8 data
// bytes) to state and counters. Returns the new state.
hal::CanBusState apply_can_error_frame(std::uint32_t error_class,
                                       const std::array<std::uint8_t, 8>& data,
                                       hal::CanBusState state, hal::CanCounters& counters) noexcept;

}  // namespace drivers
