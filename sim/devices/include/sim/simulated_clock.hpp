// hal::Clock on simulated time, for running the firmware in lockstep with the
// simulated devices (DESIGN.md §4).
//
// Lockstep scheme: the runner owns the clock and is the only one that moves
// time. One runner iteration is
//   1. the firmware runs one cycle and ends it with sleep_until_ns(deadline),
//   2. the runner steps every simulated device at now_ns(),
//   3. the runner advances the clock to the next event: the earliest of the
//      firmware's requested deadline and the devices' own next events.
// Two ways for step 1:
//  - manual (single thread, the default): the runner calls the firmware's
//    cycle function itself; sleep_until_ns() only records the deadline and
//    returns ok at once, so a cycle never blocks and the run is deterministic.
//  - threaded: the firmware's loop runs on its own thread; sleep_until_ns()
//    records the deadline and waits (an atomic wait, no lock, no allocation)
//    until the runner has advanced time to it. The runner calls
//    wait_for_sleeper() to know the cycle is over before it steps devices.
#pragma once

#include <atomic>
#include <cstdint>

#include "hal/clock.hpp"

namespace sim {

enum class LockstepMode : std::uint8_t { manual, threaded };

class SimulatedClock final : public hal::Clock {
 public:
  static constexpr hal::TimeNs kNoDeadline = INT64_MAX;

  explicit SimulatedClock(hal::TimeNs start_ns = 0,
                          LockstepMode mode = LockstepMode::manual) noexcept;

  // \note real-time safe; callable from any thread
  hal::TimeNs now_ns() const noexcept override;

  // manual: records the deadline and returns ok at once.
  // threaded: records the deadline, then waits until now_ns() >= deadline or
  // release() was called (then returns closed).
  hal::Status sleep_until_ns(hal::TimeNs deadline_ns) noexcept override;

  // Runner side. Time never goes backwards: an earlier time is ignored.
  void advance_to_ns(hal::TimeNs time_ns) noexcept;
  void advance_by_ns(hal::TimeNs duration_ns) noexcept;

  // The deadline the firmware asked for in its last sleep_until_ns(), or
  // kNoDeadline if it has not slept since the clock last moved.
  hal::TimeNs requested_deadline_ns() const noexcept;

  // threaded mode, runner side: blocks until the firmware thread is inside
  // sleep_until_ns() with a deadline after now, and returns that deadline.
  hal::TimeNs wait_for_sleeper() noexcept;

  // Wakes any sleeper for good (shutdown); later sleeps return closed.
  void release() noexcept;

  std::uint64_t sleeps() const noexcept { return sleeps_.load(std::memory_order_relaxed); }

 private:
  std::atomic<hal::TimeNs> time_ns_;
  std::atomic<hal::TimeNs> requested_deadline_ns_{kNoDeadline};
  // Counts sleeps entered; the runner waits on it in threaded mode.
  std::atomic<std::uint64_t> sleeps_{0};
  // Bumped whenever time moves or the clock is released; sleepers wait on it.
  std::atomic<std::uint64_t> epoch_{0};
  std::atomic<bool> released_{false};
  LockstepMode mode_;
  std::uint64_t sleeps_seen_by_runner_ = 0;
};

}  // namespace sim
