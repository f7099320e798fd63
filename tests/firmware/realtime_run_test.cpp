// The RT loop on the real clock: 500 Hz on a (best-effort) SCHED_FIFO thread
// pinned to CPU 0 for a few seconds, with the planner side publishing from
// another thread. Prints the cycle statistics; asserts only what a shared,
// non-RT machine can guarantee (the cycle count and consistent statistics).
#include <gtest/gtest.h>
#include <sys/mman.h>

#include <atomic>
#include <cmath>
#include <cstdio>
#include <memory>
#include <thread>

#include "doubles.hpp"
#include "drivers/linux/posix_clock.hpp"
#include "firmware/control_loop.hpp"
#include "firmware/periodic_driver.hpp"
#include "firmware/realtime_setup.hpp"

namespace {

using firmware_test::solution_at;

// A tracker streaming a new sample on every poll, on the RT thread only.
class StreamingTracker final : public firmware::WristTracker {
 public:
  explicit StreamingTracker(const hal::Clock& clock) : clock_(clock) {}
  hal::Status poll(hal::WristSample& newest) noexcept override {
    ++count_;
    newest = {};
    newest.time_ns = clock_.now_ns();
    newest.position_m = {0.002 * std::sin(static_cast<double>(count_) * 1e-3), 0.0,
                         -0.1 + 0.08 * std::sin(static_cast<double>(count_) * 2e-3)};
    return hal::Status::ok;
  }
  firmware::TrackerCounters counters() const noexcept override { return {count_, 0, 0}; }

 private:
  const hal::Clock& clock_;
  std::uint64_t count_ = 0;
};

double to_us(std::int64_t nanoseconds) {
  return static_cast<double>(nanoseconds) * 1e-3;
}

void print_summary(const char* name, const firmware::DurationSummary& summary) {
  std::printf("%-14s n=%llu min=%.1f us mean=%.1f us p99=%.1f us p99.9=%.1f us max=%.1f us\n", name,
              static_cast<unsigned long long>(summary.count), to_us(summary.min_ns),
              summary.mean_ns * 1e-3, to_us(summary.p99_ns), to_us(summary.p999_ns),
              to_us(summary.max_ns));
}

TEST(RealtimeRun, FiveHundredHertzOnTheRealClock) {
  drivers::PosixClock clock;
  firmware::ControllerConfig config = firmware_test::barrett_test_config();
  config.watchdogs.max_overruns_per_s = 10'000;  // measure, do not fault, on a shared machine
  StreamingTracker tracker(clock);
  firmware_test::FakeCommandInput commands;
  firmware_test::FakeHandActuator actuator(4);
  auto hand_box = std::make_unique<firmware::HandPoseBox>();
  auto snapshot_box = std::make_unique<firmware::SnapshotBox>();
  auto telemetry_box = std::make_unique<firmware::TelemetryBox>();
  auto log = std::make_unique<firmware::LogRing>();
  firmware::Lifecycle lifecycle(*log);
  auto loop = std::make_unique<firmware::ControlLoop>(
      config, firmware::ControlLoopPorts{actuator, tracker, commands, *hand_box, *snapshot_box,
                                         *telemetry_box, lifecycle, *log, nullptr, nullptr});
  auto driver = std::make_unique<firmware::PeriodicDriver>(clock, *loop, lifecycle, *log, 500.0,
                                                           config.watchdogs.max_overruns_per_s);
  lifecycle.configure(clock.now_ns());
  lifecycle.arm(clock.now_ns());

  firmware::RtSetupReport report;
  firmware::lock_process_memory(report);
  std::atomic<bool> stop{false};
  firmware::SpecifiedThread rt_thread;
  ASSERT_TRUE(rt_thread.start(
      firmware::thread_spec(config.threads, firmware::ThreadRole::rt_loop), true,
      [&] { driver->run(stop); }, report));

  // The planner side: a new snapshot every 20 ms, as a busy planner would.
  // The cycle count is judged against the wall time the run really took: on
  // a loaded machine 150 sleeps of 20 ms last well over 3 s.
  constexpr int kSeconds = 3;
  const std::int64_t started_ns = clock.now_ns();
  for (int tick = 0; tick < kSeconds * 50; ++tick) {
    auto& snapshot = snapshot_box->writer_slot();
    snapshot = {};
    snapshot.sequence = static_cast<std::uint64_t>(tick);
    snapshot.planner_heartbeat_ns = clock.now_ns();
    snapshot.solution_count = 2;
    snapshot.solutions[0] = solution_at(1, 0, 0, 0, 0.3, {0.2, 1.2, 1.0, 0.8});
    snapshot.solutions[1] = solution_at(2, 0.01, 0, 0, 0.2, {0.4, 1.0, 1.0, 1.0});
    snapshot_box->publish();
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  stop = true;
  rt_thread.join();
  const double elapsed_s = static_cast<double>(clock.now_ns() - started_ns) * 1e-9;
  munlockall();

  for (const std::string& failure : report.failures) {
    std::printf("best-effort: %s\n", failure.c_str());
  }
  const firmware::CycleStats& stats = driver->stats();
  std::printf("cycles=%llu overruns=%llu missed=%llu\n",
              static_cast<unsigned long long>(stats.cycles),
              static_cast<unsigned long long>(stats.overruns),
              static_cast<unsigned long long>(stats.missed_releases));
  print_summary("wake latency", stats.wake_latency.summary());
  print_summary("compute", stats.compute.summary());

  const double released = static_cast<double>(stats.cycles + stats.missed_releases);
  EXPECT_GE(released, elapsed_s * 500.0 * 0.9) << "elapsed " << elapsed_s << " s";
  // One more period than the wall time allows would mean a release ran early.
  EXPECT_LE(static_cast<double>(stats.cycles), elapsed_s * 500.0 + 1.0)
      << "elapsed " << elapsed_s << " s";
  EXPECT_EQ(stats.compute.count(), stats.cycles);
  EXPECT_GT(actuator.count(firmware_test::ActuatorCall::position), stats.cycles / 2);
  EXPECT_EQ(lifecycle.state(), firmware::LifecycleState::armed);
}

}  // namespace
