// Fuzzes the SocketCAN error-frame decoder (what the controller reports
// about the bus): any sequence of error frames, each 4 bytes of error class
// and 8 of data. Checks after every frame that it was counted, that bus-off
// is latched (only a CAN_ERR_RESTARTED frame leaves it: the controller is off
// the bus until restarted, and a stray state report must not bring it back),
// and that the bus-off and error-passive counters count entries into those
// states (a report while not already there), never frames while in them.
#include <array>
#include <cstdio>
#include <cstdlib>
#include <cstring>

#include "drivers/linux/socketcan_error_frames.hpp"
#include "fuzz_entry_points.hpp"
#include "fuzz_support.hpp"

namespace hand_fuzz {
namespace {

// linux/can/error.h (../shared/reference/devices.md): error classes, and the
// controller's passive bits in data[1].
constexpr std::uint32_t kErrorController = 0x4;    // CAN_ERR_CRTL
constexpr std::uint32_t kErrorBusOff = 0x40;       // CAN_ERR_BUSOFF
constexpr std::uint32_t kErrorRestarted = 0x100;   // CAN_ERR_RESTARTED
constexpr std::uint8_t kControllerPassive = 0x30;  // CAN_ERR_CRTL_RX_PASSIVE | TX_PASSIVE

}  // namespace

int can_error_frame_one_input(const std::uint8_t* data, std::size_t size) {
  hal::CanBusState state = hal::CanBusState::error_active;
  hal::CanCounters counters;
  constexpr std::size_t kFrameBytes = 12;
  for (std::size_t offset = 0; offset + kFrameBytes <= size; offset += kFrameBytes) {
    std::uint32_t error_class = 0;
    std::memcpy(&error_class, data + offset, sizeof(error_class));
    std::array<std::uint8_t, 8> payload{};
    std::memcpy(payload.data(), data + offset + 4, payload.size());
    const hal::CanCounters before = counters;
    const hal::CanBusState next =
        drivers::apply_can_error_frame(error_class, payload, state, counters);
    check(next == hal::CanBusState::error_active || next == hal::CanBusState::error_warning ||
          next == hal::CanBusState::error_passive || next == hal::CanBusState::bus_off);
    check(counters.error_frames == before.error_frames + 1);
    if (state == hal::CanBusState::bus_off && (error_class & kErrorRestarted) == 0) {
      check(next == hal::CanBusState::bus_off);
    }
    // An entry into bus-off is counted even when the same frame reports the
    // restart (both bits): the bus did go off.
    const bool entered_bus_off =
        state != hal::CanBusState::bus_off && (error_class & kErrorBusOff) != 0;
    check(counters.bus_off_events == before.bus_off_events + (entered_bus_off ? 1u : 0u));
    const bool passive_report =
        (error_class & kErrorController) != 0 && (payload[1] & kControllerPassive) != 0;
    const bool entered_passive = passive_report && state != hal::CanBusState::error_passive &&
                                 state != hal::CanBusState::bus_off;
    check(counters.error_passive_events ==
          before.error_passive_events + (entered_passive ? 1u : 0u));
    state = next;
  }
  return 0;
}

}  // namespace hand_fuzz

#ifndef HAND_FUZZ_NO_ENTRY_POINT
extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return hand_fuzz::can_error_frame_one_input(data, size);
}
#endif
