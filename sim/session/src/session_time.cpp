// Lockstep and realtime time for the session runner; see the header.
#include "session_time.hpp"

#include <pthread.h>
#include <sched.h>

#include <algorithm>
#include <cstring>

#include "hal/errno_text.hpp"

namespace sim::detail {

namespace {

constexpr hal::TimeNs kDeviceTickNs = 1'000'000;

class LockstepTime final : public SessionTime {
 public:
  const char* mode() const noexcept override { return "lockstep"; }
  hal::Clock& rt_clock() noexcept override { return rt_; }
  hal::Clock& bring_up_clock() noexcept override { return devices_; }
  void add_device(SteppedDevice& device) override { (void)devices_.add_device(device); }
  // Cycles take no simulated time; their compute is timed on the host's clock.
  firmware::CycleMeasurement measurement() noexcept override { return {&host_, nullptr}; }
  void run_devices_until(hal::TimeNs time_ns) override {
    (void)devices_.sleep_until_ns(time_ns);
    rt_.advance_to_ns(time_ns);
  }
  hal::TimeNs wait_for_world_turn() noexcept override {
    next_release_ns_ = rt_.wait_for_sleeper();
    return rt_.now_ns();
  }
  void step_devices() noexcept override { (void)devices_.sleep_until_ns(next_release_ns_); }
  void release_loop() noexcept override { rt_.advance_to_ns(next_release_ns_); }
  void stop_loop() noexcept override { rt_.release(); }

 private:
  SimulatedClock world_{0};
  SteppingClock devices_{world_, kDeviceTickNs};
  SimulatedClock rt_{0, LockstepMode::threaded};
  drivers::PosixClock host_;
  hal::TimeNs next_release_ns_ = 0;
};

// The simulated devices must answer like hardware, within the Barrett
// driver's 10 ms reply deadline, so the world thread keeps off the planner's
// CPUs and runs just below the RT loop's priority: measured on a loaded
// 2-core machine, unpinned the devices stepped up to 23 ms late and pinned at
// normal priority up to 12 ms, and the loop latched actuator_not_answering.
// It shares the RT loop's CPU, where the loop takes tens of microseconds per
// cycle. Best effort: a refusal goes into the report.
void make_world_thread_timely(const firmware::ThreadTable& threads,
                              std::vector<std::string>& failures) {
  const firmware::ThreadSpec& rt = firmware::thread_spec(threads, firmware::ThreadRole::rt_loop);
  if (rt.policy == firmware::SchedulingPolicy::fifo && rt.priority > 1) {
    sched_param param{};
    param.sched_priority = rt.priority - 1;
    const int error = pthread_setschedparam(pthread_self(), SCHED_FIFO, &param);
    if (error != 0) {
      failures.push_back("device thread: SCHED_FIFO " + std::to_string(param.sched_priority) +
                         " refused: " + hal::errno_text(error));
    }
  }
  if (rt.cpu < 0) {
    return;
  }
  cpu_set_t set;
  CPU_ZERO(&set);
  CPU_SET(static_cast<unsigned>(rt.cpu), &set);
  const int error = pthread_setaffinity_np(pthread_self(), sizeof set, &set);
  if (error != 0) {
    failures.push_back("device thread: CPU " + std::to_string(rt.cpu) +
                       " refused: " + hal::errno_text(error));
  }
}

class RealtimeTime final : public SessionTime {
 public:
  const char* mode() const noexcept override { return "realtime"; }
  hal::Clock& rt_clock() noexcept override { return clock_; }
  hal::Clock& bring_up_clock() noexcept override { return devices_; }
  void add_device(SteppedDevice& device) override { (void)devices_.add_device(device); }
  firmware::CycleMeasurement measurement() noexcept override { return {}; }
  void start_time_line() noexcept override { clock_.restart(); }
  void run_devices_until(hal::TimeNs time_ns) override { (void)devices_.sleep_until_ns(time_ns); }
  void after_arm(const firmware::ThreadTable& threads,
                 std::vector<std::string>& failures) override {
    make_world_thread_timely(threads, failures);
    next_tick_ns_ = clock_.now_ns() + kDeviceTickNs;
  }
  hal::TimeNs wait_for_world_turn() noexcept override {
    (void)clock_.sleep_until_ns(next_tick_ns_);
    const hal::TimeNs now_ns = clock_.now_ns();
    late_.record(now_ns - next_tick_ns_);
    // Late (host load): the next tick a full tick from now, so a thread that
    // cannot keep up still sleeps (it may run SCHED_FIFO) instead of spinning.
    next_tick_ns_ = std::max(next_tick_ns_ + kDeviceTickNs, now_ns + kDeviceTickNs / 2);
    return now_ns;
  }
  void step_devices() noexcept override {
    const hal::TimeNs started_ns = clock_.now_ns();
    devices_.step_devices();
    step_.record(clock_.now_ns() - started_ns);
  }
  void finish(SessionResult& result) const override {
    result.device_step_late_us_p99 = static_cast<double>(late_.percentile_ns(0.99)) * 1e-3;
    result.device_step_late_us_max = static_cast<double>(late_.max_ns()) * 1e-3;
    result.device_step_us_p99 = static_cast<double>(step_.percentile_ns(0.99)) * 1e-3;
    result.device_step_us_max = static_cast<double>(step_.max_ns()) * 1e-3;
  }

 private:
  drivers::PosixClock posix_;
  SessionWallClock clock_{posix_};  // time 0 at the session's start
  SteppingClock devices_{clock_, kRealTime, kDeviceTickNs};
  hal::TimeNs next_tick_ns_ = 0;
  firmware::DurationHistogram late_{1'000};
  firmware::DurationHistogram step_{1'000};
};

}  // namespace

void SessionTime::after_arm(const firmware::ThreadTable& /*threads*/,
                            std::vector<std::string>& /*failures*/) {}

std::unique_ptr<SessionTime> make_lockstep_time() {
  return std::make_unique<LockstepTime>();
}

std::unique_ptr<SessionTime> make_realtime_time() {
  return std::make_unique<RealtimeTime>();
}

}  // namespace sim::detail
