// Absolute-deadline periodic execution with per-cycle measurement.
#include "firmware/periodic_driver.hpp"

#include <algorithm>
#include <cmath>

namespace firmware {

PeriodicDriver::PeriodicDriver(hal::Clock& clock, ControlLoop& loop, Lifecycle& lifecycle,
                               LogRing& log, double rate_hz, std::uint32_t max_overruns_per_s,
                               const CycleMeasurement& measurement) noexcept
    : clock_(clock),
      loop_(loop),
      lifecycle_(lifecycle),
      log_(log),
      period_ns_(static_cast<hal::TimeNs>(std::llround(1e9 / rate_hz))),
      max_overruns_per_s_(max_overruns_per_s),
      measurement_(measurement),
      cycles_per_window_(std::max<std::uint64_t>(1, static_cast<std::uint64_t>(rate_hz))) {}

void PeriodicDriver::start() noexcept {
  next_release_ns_ = clock_.now_ns() + period_ns_;
  if (measurement_.thread_allocations != nullptr) {
    allocations_at_start_ = measurement_.thread_allocations();
    stats_.allocations_counted = true;
  }
}

bool PeriodicDriver::step() noexcept {
  if (clock_.sleep_until_ns(next_release_ns_) != hal::Status::ok) {
    return false;
  }
  const hal::TimeNs woke_ns = clock_.now_ns();
  const hal::Clock* compute_clock = measurement_.compute_clock;
  const hal::TimeNs compute_start_ns = compute_clock != nullptr ? compute_clock->now_ns() : 0;
  loop_.run_cycle(woke_ns);
  const hal::TimeNs compute_end_ns = compute_clock != nullptr ? compute_clock->now_ns() : 0;
  const hal::TimeNs done_ns = clock_.now_ns();
  const hal::TimeNs compute_ns =
      compute_clock != nullptr ? compute_end_ns - compute_start_ns : done_ns - woke_ns;
  if (measurement_.thread_allocations != nullptr) {
    stats_.allocations_after_arm = measurement_.thread_allocations() - allocations_at_start_;
  }
  if (compute_ns > period_ns_) {
    ++stats_.compute_over_period;
  }

  stats_.wake_latency.record(woke_ns - next_release_ns_);
  stats_.compute.record(compute_ns);
  ++stats_.cycles;

  next_release_ns_ += period_ns_;
  if (done_ns > next_release_ns_) {
    ++stats_.overruns;
    ++window_overruns_;
    // Skip the release points already past instead of running a burst of
    // late cycles back to back.
    const hal::TimeNs behind_ns = done_ns - next_release_ns_;
    const auto skipped = static_cast<std::uint64_t>(behind_ns / period_ns_) + 1;
    stats_.missed_releases += skipped;
    next_release_ns_ += static_cast<hal::TimeNs>(skipped) * period_ns_;
  }
  if (window_overruns_ > max_overruns_per_s_ && lifecycle_.state() == LifecycleState::armed) {
    log_.push(done_ns, LogEvent::overrun_budget_exceeded, window_overruns_, max_overruns_per_s_);
    lifecycle_.raise_fault(done_ns, TransitionReason::overrun_budget_exceeded);
  }
  if (++window_cycles_ >= cycles_per_window_) {
    window_cycles_ = 0;
    window_overruns_ = 0;
  }
  loop_.set_cycle_measurements(stats_.overruns, compute_ns, stats_.compute.max_ns());
  return true;
}

void PeriodicDriver::run(const std::atomic<bool>& stop) noexcept {
  start();
  while (!stop.load(std::memory_order_acquire) && !loop_.shutdown_requested() &&
         lifecycle_.state() != LifecycleState::shut_down) {
    if (!step()) {
      break;
    }
  }
}

}  // namespace firmware
