// Test doubles for the protocol tests: a clock that jumps to each deadline,
// and a scripted CAN bus that records sent frames and answers through a
// responder function (frames become receivable when the clock passes their
// delivery time).
#pragma once

#include <deque>
#include <functional>
#include <iterator>
#include <vector>

#include "hal/can_bus.hpp"
#include "hal/clock.hpp"

namespace test_fakes {

class SteppedClock final : public hal::Clock {
 public:
  hal::TimeNs now_ns() const noexcept override { return now_ns_; }
  hal::Status sleep_until_ns(hal::TimeNs deadline_ns) noexcept override {
    if (deadline_ns > now_ns_) {
      now_ns_ = deadline_ns;
    }
    return hal::Status::ok;
  }
  void advance_ns(hal::TimeNs delta_ns) noexcept { now_ns_ += delta_ns; }

 private:
  hal::TimeNs now_ns_ = 1'000'000'000;
};

struct SentFrame {
  hal::CanFrame frame;
  hal::TimeNs time_ns = 0;
};

class ScriptedCanBus final : public hal::CanBus {
 public:
  // Called for each sent frame; push replies with reply().
  using Responder = std::function<void(const hal::CanFrame& sent, ScriptedCanBus& bus)>;

  explicit ScriptedCanBus(const hal::Clock& clock) : clock_(clock) {}

  void set_responder(Responder responder) { responder_ = std::move(responder); }
  // Queues a frame delivered latency_ns after now.
  void reply(const hal::CanFrame& frame, hal::TimeNs latency_ns = 100'000) {
    const SentFrame pending{frame, clock_.now_ns() + latency_ns};
    // Keep delivery order by time; equal times stay in the order queued.
    auto it = pending_.end();
    while (it != pending_.begin() && std::prev(it)->time_ns > pending.time_ns) {
      --it;
    }
    pending_.insert(it, pending);
  }

  hal::Status send(const hal::CanFrame& frame, hal::TimeNs) noexcept override {
    if (state_ == hal::CanBusState::bus_off) {
      return hal::Status::bus_off;
    }
    sent_.push_back({frame, clock_.now_ns()});
    if (responder_) {
      responder_(frame, *this);
    }
    return hal::Status::ok;
  }
  hal::Status receive(hal::CanFrame& frame) noexcept override {
    if (pending_.empty() || pending_.front().time_ns > clock_.now_ns()) {
      return hal::Status::would_block;
    }
    frame = pending_.front().frame;
    pending_.pop_front();
    return hal::Status::ok;
  }
  hal::Status set_filters(std::span<const hal::CanFilter>) noexcept override {
    return hal::Status::ok;
  }
  hal::CanBusState state() const noexcept override { return state_; }
  hal::CanCounters counters() const noexcept override { return {}; }

  void set_state(hal::CanBusState state) { state_ = state; }
  const std::vector<SentFrame>& sent() const { return sent_; }
  void clear_sent() { sent_.clear(); }
  // Pre-sizes the record of sent frames so allocation tests measure only the driver.
  void reserve_sent(std::size_t count) { sent_.reserve(count); }

 private:
  const hal::Clock& clock_;
  Responder responder_;
  std::deque<SentFrame> pending_;
  std::vector<SentFrame> sent_;
  hal::CanBusState state_ = hal::CanBusState::error_active;
};

}  // namespace test_fakes
