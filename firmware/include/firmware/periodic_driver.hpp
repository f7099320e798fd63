// Drives ControlLoop::run_cycle at a fixed rate on absolute deadlines
// (hal::Clock::sleep_until_ns; clock_nanosleep TIMER_ABSTIME on Linux) and
// measures every cycle: wake-up latency, compute time, overruns. Too many
// overruns within one second raise the overrun fault. Optionally it also
// counts the RT thread's heap allocations after arming (an interposed
// counter, e.g. allocation_counter) and times the compute on a second clock
// (lockstep: the loop's clock is simulated, compute is measured on the host's).
#pragma once

#include <atomic>
#include <cstdint>

#include "firmware/control_loop.hpp"
#include "firmware/duration_histogram.hpp"
#include "firmware/lifecycle.hpp"
#include "firmware/log_ring.hpp"
#include "hal/clock.hpp"

namespace firmware {

struct CycleStats {
  std::uint64_t cycles = 0;
  std::uint64_t overruns = 0;             // cycles that ended after the next release point
  std::uint64_t missed_releases = 0;      // release points skipped to catch up
  DurationHistogram wake_latency{1'000};  // 1 us bins, up to 8.2 ms
  DurationHistogram compute{100};         // 0.1 us bins, up to 0.82 ms
  std::uint64_t compute_over_period = 0;  // compute (on the compute clock) longer than a period
  bool allocations_counted = false;
  std::uint64_t allocations_after_arm = 0;  // RT thread, from start() to the last cycle
};

// The calling thread's heap allocation count; must not allocate itself.
using ThreadAllocationCounter = std::uint64_t (*)() noexcept;

struct CycleMeasurement {
  const hal::Clock* compute_clock = nullptr;  // nullptr: the loop's clock
  ThreadAllocationCounter thread_allocations = nullptr;
};

class PeriodicDriver {
 public:
  PeriodicDriver(hal::Clock& clock, ControlLoop& loop, Lifecycle& lifecycle, LogRing& log,
                 double rate_hz, std::uint32_t max_overruns_per_s,
                 const CycleMeasurement& measurement = {}) noexcept;

  // Sets the first release point one period from now. Call before step().
  void start() noexcept;

  // Sleeps until the next release point, runs one cycle, measures it.
  // Returns false if the clock's sleep failed.
  // \note real-time safe
  bool step() noexcept;

  // RT thread: steps until stop is set, the user asked to shut down or the
  // lifecycle is shut down.
  void run(const std::atomic<bool>& stop) noexcept;

  // The driver's thread, or any thread after it stopped.
  const CycleStats& stats() const noexcept { return stats_; }
  hal::TimeNs period_ns() const noexcept { return period_ns_; }

 private:
  hal::Clock& clock_;
  ControlLoop& loop_;
  Lifecycle& lifecycle_;
  LogRing& log_;
  hal::TimeNs period_ns_;
  std::uint32_t max_overruns_per_s_;
  CycleMeasurement measurement_;
  std::uint64_t allocations_at_start_ = 0;
  std::uint64_t cycles_per_window_;
  hal::TimeNs next_release_ns_ = 0;
  std::uint64_t window_cycles_ = 0;
  std::uint32_t window_overruns_ = 0;
  CycleStats stats_;
};

}  // namespace firmware
