// Opens the CAN bus a bring-up tool was pointed at: a SocketCAN interface
// name (can0, vcan0), or cannelloni:REMOTE_PORT[:LOCAL_PORT] for cannelloni
// v2 over loopback UDP (a simulator on a machine without kernel CAN).
#pragma once

#include <memory>
#include <string>
#include <string_view>

#include "hal/can_bus.hpp"
#include "hal/clock.hpp"

namespace tools {

// nullptr with error set (naming the interface and the problem) on failure.
std::unique_ptr<hal::CanBus> open_can_bus(std::string_view spec, const hal::Clock& clock,
                                          std::string& error);

}  // namespace tools
