// In-process CAN bus: per-pair SPSC rings, global send order; see the header.
#include "sim/virtual_can_bus.hpp"

namespace sim {

VirtualCanBus::VirtualCanBus(std::size_t endpoint_count, std::size_t queue_capacity) {
  endpoints_.reserve(endpoint_count);
  for (std::size_t i = 0; i < endpoint_count; ++i) {
    endpoints_.push_back(std::unique_ptr<VirtualCanEndpoint>(new VirtualCanEndpoint(*this, i)));
  }
  rings_.reserve(endpoint_count * endpoint_count);
  for (std::size_t i = 0; i < endpoint_count * endpoint_count; ++i) {
    rings_.push_back(std::make_unique<Ring>(queue_capacity));
  }
}

bool VirtualCanEndpoint::accepts(const hal::CanFrame& frame) const noexcept {
  if (filters_.empty()) {
    return true;
  }
  for (const hal::CanFilter& filter : filters_) {
    const bool match = (frame.id & filter.mask) == (filter.id & filter.mask);
    if (match != filter.invert) {
      return true;
    }
  }
  return false;
}

hal::Status VirtualCanEndpoint::send(const hal::CanFrame& frame, hal::TimeNs) noexcept {
  if (frame.dlc > 8 || frame.id > (frame.extended ? 0x1FFFFFFFu : 0x7FFu)) {
    counters_.tx_dropped.fetch_add(1, std::memory_order_relaxed);
    return hal::Status::invalid_argument;
  }
  if (state() == hal::CanBusState::bus_off) {
    counters_.tx_dropped.fetch_add(1, std::memory_order_relaxed);
    return hal::Status::bus_off;
  }
  const std::uint64_t sequence = bus_.next_sequence_.fetch_add(1, std::memory_order_relaxed);
  for (std::size_t receiver = 0; receiver < bus_.endpoint_count(); ++receiver) {
    VirtualCanEndpoint& target = bus_.endpoint(receiver);
    if ((receiver == index_ && !receive_own_) || target.state() == hal::CanBusState::bus_off ||
        !target.accepts(frame)) {
      continue;
    }
    if (!bus_.ring(index_, receiver).push(VirtualCanBus::SequencedFrame{sequence, frame})) {
      target.counters_.rx_overflows.fetch_add(1, std::memory_order_relaxed);
    }
  }
  counters_.frames_tx.fetch_add(1, std::memory_order_relaxed);
  return hal::Status::ok;
}

hal::Status VirtualCanEndpoint::receive(hal::CanFrame& frame) noexcept {
  if (state() == hal::CanBusState::bus_off) {
    return hal::Status::would_block;
  }
  VirtualCanBus::Ring* oldest = nullptr;
  std::uint64_t oldest_sequence = UINT64_MAX;
  for (std::size_t sender = 0; sender < bus_.endpoint_count(); ++sender) {
    VirtualCanBus::Ring& ring = bus_.ring(sender, index_);
    if (ring.read_available() > 0 && ring.front().sequence < oldest_sequence) {
      oldest_sequence = ring.front().sequence;
      oldest = &ring;
    }
  }
  if (oldest == nullptr) {
    return hal::Status::would_block;
  }
  frame = oldest->front().frame;
  oldest->pop();
  counters_.frames_rx.fetch_add(1, std::memory_order_relaxed);
  return hal::Status::ok;
}

hal::Status VirtualCanEndpoint::set_filters(std::span<const hal::CanFilter> filters) noexcept {
  if (filters.size() > hal::CanBus::kMaxFilters) {
    return hal::Status::invalid_argument;
  }
  filters_.assign(filters.begin(), filters.end());
  return hal::Status::ok;
}

hal::CanBusState VirtualCanEndpoint::state() const noexcept {
  return state_.load(std::memory_order_acquire);
}

void VirtualCanEndpoint::inject_state(hal::CanBusState state) noexcept {
  const hal::CanBusState previous = state_.exchange(state, std::memory_order_acq_rel);
  if (previous == state) {
    return;
  }
  counters_.error_frames.fetch_add(1, std::memory_order_relaxed);
  if (state == hal::CanBusState::bus_off) {
    counters_.bus_off_events.fetch_add(1, std::memory_order_relaxed);
  } else if (state == hal::CanBusState::error_passive) {
    counters_.error_passive_events.fetch_add(1, std::memory_order_relaxed);
  }
}

hal::CanCounters VirtualCanEndpoint::counters() const noexcept {
  hal::CanCounters result;
  result.frames_tx = counters_.frames_tx.load(std::memory_order_relaxed);
  result.frames_rx = counters_.frames_rx.load(std::memory_order_relaxed);
  result.tx_dropped = counters_.tx_dropped.load(std::memory_order_relaxed);
  result.rx_overflows = counters_.rx_overflows.load(std::memory_order_relaxed);
  result.bus_off_events = counters_.bus_off_events.load(std::memory_order_relaxed);
  result.error_passive_events = counters_.error_passive_events.load(std::memory_order_relaxed);
  result.error_frames = counters_.error_frames.load(std::memory_order_relaxed);
  return result;
}

}  // namespace sim
