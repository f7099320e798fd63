// Classic CAN bus interface (11- or 29-bit IDs, up to 8 data bytes): the
// Barrett pucks use 1 Mbit/s classic CAN with 11-bit IDs; there is no CAN FD.
#pragma once

#include <array>
#include <cstdint>
#include <span>

#include "hal/clock.hpp"
#include "hal/status.hpp"

namespace hal {

struct CanFrame {
  std::uint32_t id = 0;  // 11-bit (standard) or 29-bit (extended) identifier, no flag bits
  std::uint8_t dlc = 0;  // 0..8
  bool extended = false;
  bool remote = false;
  std::array<std::uint8_t, 8> data{};
};

// Accept a frame when (frame.id & mask) == (id & mask); invert flips that.
struct CanFilter {
  std::uint32_t id = 0;
  std::uint32_t mask = 0;
  bool invert = false;
};

enum class CanBusState : std::uint8_t { error_active, error_warning, error_passive, bus_off };

struct CanCounters {
  std::uint64_t frames_tx = 0;
  std::uint64_t frames_rx = 0;
  std::uint64_t tx_dropped = 0;    // send failed (queue full, deadline, bus-off)
  std::uint64_t rx_overflows = 0;  // frames lost because the receive queue was full
  std::uint64_t error_frames = 0;  // error frames received from the controller
  std::uint64_t bus_off_events = 0;
  std::uint64_t error_passive_events = 0;
  std::uint64_t controller_problems = 0;
  std::uint64_t protocol_violations = 0;
  std::uint64_t ack_errors = 0;
};

class CanBus {
 public:
  static constexpr std::size_t kMaxFilters = 64;

  virtual ~CanBus() = default;

  // Queues one frame. Gives up at the deadline (now or earlier: try once)
  // with timeout; bus_off when the controller is bus-off.
  // \note real-time safe
  virtual Status send(const CanFrame& frame, TimeNs deadline_ns) noexcept = 0;

  // Takes the oldest pending frame, or returns would_block at once.
  // Error frames are consumed internally and reflected in state()/counters().
  // \note real-time safe
  virtual Status receive(CanFrame& frame) noexcept = 0;

  // Replaces the receive filters (empty: accept everything). Configuration time.
  virtual Status set_filters(std::span<const CanFilter> filters) noexcept = 0;

  // \note real-time safe
  virtual CanBusState state() const noexcept = 0;

  // \note real-time safe
  virtual CanCounters counters() const noexcept = 0;
};

}  // namespace hal
