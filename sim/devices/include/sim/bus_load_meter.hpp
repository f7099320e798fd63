// A hal::CanBus decorator that counts the bits of every frame the host sends
// and receives, for the report's bus load. On a bus with one host and the
// hand's pucks every frame passes the host, so this is the whole bus traffic.
// Bits per frame are the nominal frame length without stuff bits (standard
// data frame: 44 + 8 * DLC bits, extended 64 + 8 * DLC, plus 3 bits of
// intermission), so the load is a slight underestimate (stuffing adds up to
// about 20 %).
#pragma once

#include <atomic>
#include <cstdint>

#include "hal/can_bus.hpp"

namespace sim {

constexpr std::uint64_t nominal_can_frame_bits(const hal::CanFrame& frame) noexcept {
  const std::uint64_t data_bits = frame.remote ? 0U : 8U * frame.dlc;
  return (frame.extended ? 64U : 44U) + data_bits + 3U;
}

class BusLoadMeter final : public hal::CanBus {
 public:
  explicit BusLoadMeter(hal::CanBus& bus) noexcept : bus_(bus) {}

  hal::Status send(const hal::CanFrame& frame, hal::TimeNs deadline_ns) noexcept override {
    const hal::Status status = bus_.send(frame, deadline_ns);
    if (status == hal::Status::ok) {
      bits_.fetch_add(nominal_can_frame_bits(frame), std::memory_order_relaxed);
    }
    return status;
  }
  hal::Status receive(hal::CanFrame& frame) noexcept override {
    const hal::Status status = bus_.receive(frame);
    if (status == hal::Status::ok) {
      bits_.fetch_add(nominal_can_frame_bits(frame), std::memory_order_relaxed);
    }
    return status;
  }
  hal::Status set_filters(std::span<const hal::CanFilter> filters) noexcept override {
    return bus_.set_filters(filters);
  }
  hal::CanBusState state() const noexcept override { return bus_.state(); }
  hal::CanCounters counters() const noexcept override { return bus_.counters(); }

  std::uint64_t bits() const noexcept { return bits_.load(std::memory_order_relaxed); }

 private:
  hal::CanBus& bus_;
  std::atomic<std::uint64_t> bits_{0};
};

}  // namespace sim
