// Simulated time for lockstep runs; see the header for the scheme.
#include "sim/simulated_clock.hpp"

namespace sim {

SimulatedClock::SimulatedClock(hal::TimeNs start_ns, LockstepMode mode) noexcept
    : time_ns_(start_ns), mode_(mode) {}

hal::TimeNs SimulatedClock::now_ns() const noexcept {
  return time_ns_.load(std::memory_order_acquire);
}

hal::Status SimulatedClock::sleep_until_ns(hal::TimeNs deadline_ns) noexcept {
  requested_deadline_ns_.store(deadline_ns, std::memory_order_release);
  sleeps_.fetch_add(1, std::memory_order_acq_rel);
  sleeps_.notify_all();
  if (mode_ == LockstepMode::manual) {
    return hal::Status::ok;
  }
  for (;;) {
    const std::uint64_t epoch = epoch_.load(std::memory_order_acquire);
    if (released_.load(std::memory_order_acquire)) {
      return hal::Status::closed;
    }
    if (time_ns_.load(std::memory_order_acquire) >= deadline_ns) {
      return hal::Status::ok;
    }
    epoch_.wait(epoch, std::memory_order_acquire);
  }
}

void SimulatedClock::advance_to_ns(hal::TimeNs time_ns) noexcept {
  const hal::TimeNs current = time_ns_.load(std::memory_order_acquire);
  if (time_ns <= current) {
    return;
  }
  // The deadline is consumed once time moves: the next cycle asks anew.
  requested_deadline_ns_.store(kNoDeadline, std::memory_order_release);
  time_ns_.store(time_ns, std::memory_order_release);
  epoch_.fetch_add(1, std::memory_order_acq_rel);
  epoch_.notify_all();
}

void SimulatedClock::advance_by_ns(hal::TimeNs duration_ns) noexcept {
  if (duration_ns > 0) {
    advance_to_ns(now_ns() + duration_ns);
  }
}

hal::TimeNs SimulatedClock::requested_deadline_ns() const noexcept {
  return requested_deadline_ns_.load(std::memory_order_acquire);
}

hal::TimeNs SimulatedClock::wait_for_sleeper() noexcept {
  for (;;) {
    const std::uint64_t seen = sleeps_.load(std::memory_order_acquire);
    if (seen != sleeps_seen_by_runner_ || released_.load(std::memory_order_acquire)) {
      sleeps_seen_by_runner_ = seen;
      return requested_deadline_ns();
    }
    sleeps_.wait(seen, std::memory_order_acquire);
  }
}

void SimulatedClock::release() noexcept {
  released_.store(true, std::memory_order_release);
  epoch_.fetch_add(1, std::memory_order_acq_rel);
  epoch_.notify_all();
  sleeps_.fetch_add(1, std::memory_order_acq_rel);
  sleeps_.notify_all();
}

}  // namespace sim
