// In-process CAN bus with any number of endpoints, each a hal::CanBus: the
// simulator's bus for lockstep runs (the firmware's Barrett driver on one
// endpoint, the puck emulator on another).
//
// Delivery: a frame sent by one endpoint reaches every other endpoint whose
// filters accept it (and the sender itself only with set_receive_own(true)),
// in the global order of sends. Endpoints in bus-off neither send nor receive.
//
// Threads: each ordered pair of endpoints (sender, receiver) has its own
// lock-free single-producer/single-consumer ring, allocated at construction,
// so send() and receive() are wait-free and allocate nothing. The claim holds
// when each endpoint is used by one thread at a time (the emulator's thread
// owns its endpoint, the RT loop owns the firmware's). Frames carry a global
// sequence number, and receive() takes the lowest one among its rings; with
// two senders on two threads a frame may still arrive after a later-numbered
// one that was pushed first (like losing arbitration), never out of order
// from one sender.
// set_filters() and set_receive_own() are configuration time: call them before
// other threads send.
#pragma once

#include <atomic>
#include <boost/container/static_vector.hpp>
#include <boost/lockfree/spsc_queue.hpp>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <span>
#include <vector>

#include "hal/can_bus.hpp"

namespace sim {

class VirtualCanBus;

class VirtualCanEndpoint final : public hal::CanBus {
 public:
  // \note real-time safe, wait-free, allocation-free
  hal::Status send(const hal::CanFrame& frame, hal::TimeNs deadline_ns) noexcept override;
  // \note real-time safe, wait-free, allocation-free
  hal::Status receive(hal::CanFrame& frame) noexcept override;
  hal::Status set_filters(std::span<const hal::CanFilter> filters) noexcept override;
  hal::CanBusState state() const noexcept override;
  hal::CanCounters counters() const noexcept override;

  // Delivers this endpoint's own frames back to it (off by default, as
  // SocketCAN's RECV_OWN_MSGS). Configuration time.
  void set_receive_own(bool enabled) noexcept { receive_own_ = enabled; }

  // Forces the controller state for fault tests; counts the transition as
  // SocketCAN's error frames would (one error frame per change). Any thread.
  void inject_state(hal::CanBusState state) noexcept;

  std::size_t index() const noexcept { return index_; }

  // True when the filters let the frame in. Exposed for tests.
  bool accepts(const hal::CanFrame& frame) const noexcept;

 private:
  friend class VirtualCanBus;
  VirtualCanEndpoint(VirtualCanBus& bus, std::size_t index) noexcept : bus_(bus), index_(index) {}

  struct AtomicCounters {
    std::atomic<std::uint64_t> frames_tx{0};
    std::atomic<std::uint64_t> frames_rx{0};
    std::atomic<std::uint64_t> tx_dropped{0};
    std::atomic<std::uint64_t> rx_overflows{0};
    std::atomic<std::uint64_t> bus_off_events{0};
    std::atomic<std::uint64_t> error_passive_events{0};
    std::atomic<std::uint64_t> error_frames{0};
  };

  VirtualCanBus& bus_;
  std::size_t index_;
  bool receive_own_ = false;
  std::atomic<hal::CanBusState> state_{hal::CanBusState::error_active};
  boost::container::static_vector<hal::CanFilter, hal::CanBus::kMaxFilters> filters_;
  AtomicCounters counters_;
};

class VirtualCanBus {
 public:
  // Each (sender, receiver) ring holds queue_capacity frames; a full ring
  // drops the frame and counts an rx overflow at the receiver.
  VirtualCanBus(std::size_t endpoint_count, std::size_t queue_capacity = 256);
  VirtualCanBus(const VirtualCanBus&) = delete;
  VirtualCanBus& operator=(const VirtualCanBus&) = delete;

  VirtualCanEndpoint& endpoint(std::size_t index) noexcept { return *endpoints_[index]; }
  std::size_t endpoint_count() const noexcept { return endpoints_.size(); }

  // Frames delivered through the bus since construction (for bus-load figures).
  std::uint64_t frames_sent() const noexcept {
    return next_sequence_.load(std::memory_order_relaxed);
  }

 private:
  friend class VirtualCanEndpoint;
  struct SequencedFrame {
    std::uint64_t sequence = 0;
    hal::CanFrame frame;
  };
  using Ring = boost::lockfree::spsc_queue<SequencedFrame>;

  Ring& ring(std::size_t sender, std::size_t receiver) noexcept {
    return *rings_[sender * endpoints_.size() + receiver];
  }

  std::vector<std::unique_ptr<VirtualCanEndpoint>> endpoints_;
  std::vector<std::unique_ptr<Ring>> rings_;
  std::atomic<std::uint64_t> next_sequence_{0};
};

}  // namespace sim
