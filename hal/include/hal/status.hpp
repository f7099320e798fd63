// Status codes returned across every hal/ interface: no exceptions cross it.
#pragma once

#include <cstdint>
#include <string_view>

namespace hal {

enum class Status : std::uint8_t {
  ok,
  would_block,       // nothing to read / no room to write right now; try next cycle
  timeout,           // a deadline passed before the operation could complete
  closed,            // the device or peer went away
  io_error,          // the operating system reported an error
  invalid_argument,  // the caller asked for something the device cannot do
  not_supported,     // the backend does not implement this (for example modem lines on a pty)
  bus_off,           // CAN controller is bus-off: nothing can be sent
};

constexpr std::string_view to_string(Status status) noexcept {
  switch (status) {
    case Status::ok:
      return "ok";
    case Status::would_block:
      return "would_block";
    case Status::timeout:
      return "timeout";
    case Status::closed:
      return "closed";
    case Status::io_error:
      return "io_error";
    case Status::invalid_argument:
      return "invalid_argument";
    case Status::not_supported:
      return "not_supported";
    case Status::bus_off:
      return "bus_off";
  }
  return "unknown";
}

}  // namespace hal
