// Error classes and controller detail bits from linux/can/error.h.
#include "drivers/linux/socketcan_error_frames.hpp"

#include <linux/can/error.h>

namespace drivers {
namespace {

// Newer kernels report the return to error-active in the controller byte.
constexpr std::uint8_t kCrtlActive = 0x40;

}  // namespace

hal::CanBusState apply_can_error_frame(std::uint32_t error_class,
                                       const std::array<std::uint8_t, 8>& data,
                                       hal::CanBusState state,
                                       hal::CanCounters& counters) noexcept {
  ++counters.error_frames;
  if ((error_class & CAN_ERR_CRTL) != 0) {
    ++counters.controller_problems;
    const std::uint8_t detail = data[1];
    if ((detail & (CAN_ERR_CRTL_RX_OVERFLOW | CAN_ERR_CRTL_TX_OVERFLOW)) != 0) {
      ++counters.rx_overflows;
    }
    if (state == hal::CanBusState::bus_off) {
      // Latched: a bus-off controller is off the bus until it is restarted
      // (CAN_ERR_RESTARTED, below), so a state report while bus-off (a
      // stray or corrupt frame) must not bring it back. The fuzz target
      // can_error_frame_fuzz found CRTL passive and active reports doing so.
    } else if ((detail & (CAN_ERR_CRTL_RX_PASSIVE | CAN_ERR_CRTL_TX_PASSIVE)) != 0) {
      if (state != hal::CanBusState::error_passive) {
        ++counters.error_passive_events;
      }
      state = hal::CanBusState::error_passive;
    } else if ((detail & (CAN_ERR_CRTL_RX_WARNING | CAN_ERR_CRTL_TX_WARNING)) != 0) {
      if (state == hal::CanBusState::error_active) {
        state = hal::CanBusState::error_warning;
      }
    } else if ((detail & kCrtlActive) != 0) {
      state = hal::CanBusState::error_active;
    }
  }
  if ((error_class & CAN_ERR_PROT) != 0) {
    ++counters.protocol_violations;
  }
  if ((error_class & CAN_ERR_ACK) != 0) {
    ++counters.ack_errors;
  }
  if ((error_class & CAN_ERR_BUSOFF) != 0) {
    if (state != hal::CanBusState::bus_off) {
      ++counters.bus_off_events;
    }
    state = hal::CanBusState::bus_off;
  }
  if ((error_class & CAN_ERR_RESTARTED) != 0) {
    state = hal::CanBusState::error_active;
  }
  return state;
}

}  // namespace drivers
