// handctl latency: the wake-up latency of the real RT loop on this machine.
// Runs ControlLoop under PeriodicDriver on the configuration's rt_loop thread
// (period from rt.rate_hz, policy, priority, CPU) with the same real-time
// set-up as handctl run, but over still devices: an idle hand at its open
// posture, a tracker reporting one fixed pose, no button. No CAN bus or
// tracker is needed, so the figure can be compared with cyclictest
// (toolchain/latency-compare.sh) on the prosthesis computer itself.
#include <sys/mman.h>

#include <array>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <thread>
#include <vector>

#include "cli/command_line.hpp"
#include "cli/validators.hpp"
#include "drivers/linux/posix_clock.hpp"
#include "firmware/config_parser.hpp"
#include "firmware/control_loop.hpp"
#include "firmware/periodic_driver.hpp"
#include "firmware/realtime_setup.hpp"
#include "tools/tools.hpp"

namespace tools {
namespace {

struct LatencyOptions {
  std::string config_path;
  double duration_s = 10.0;
  std::string histogram_path;  // empty: no histogram file
  bool best_effort = false;
};

// nullopt: parsed; else the exit code.
std::optional<int> parse_options(std::span<const std::string_view> arguments,
                                 LatencyOptions& options) {
  cli::CommandLine command_line(
      "handctl latency",
      "Runs the RT loop over still devices (no hand, tracker or button needed) on\n"
      "the configuration's rt_loop thread at rt.rate_hz and prints the wake-up\n"
      "latency distribution (now - release point, right after the sleep returns)\n"
      "and the loop's compute time, in microseconds.");
  CLI::App& app = command_line.app();
  app.add_option("--config", options.config_path, "the controller configuration")
      ->required()
      ->type_name("FILE.yaml");
  app.add_option("--duration-s", options.duration_s, "how long to measure (default 10)")
      ->type_name("S")
      ->check(cli::number("a number of seconds > 0", [](double value) { return value > 0.0; }));
  app.add_flag("--best-effort", options.best_effort, "measure even if real-time set-up fails");
  app.add_option("--histogram", options.histogram_path,
                 "write the wake-up latencies as cyclictest's\n"
                 "--histfile does (one line per microsecond\n"
                 "bin: bin count), for a like-for-like merge")
      ->type_name("FILE");
  return command_line.parse(arguments);
}

// An idle hand: accepts every command, reports its open posture, healthy.
class StillHand final : public firmware::HandActuator {
 public:
  explicit StillHand(const firmware::ControllerConfig& config) : dof_count_(config.dofs.size()) {
    for (std::size_t index = 0; index < dof_count_; ++index) {
      feedback_.position_rad[index] = config.dofs[index].open_rad;
      names_.push_back(config.dofs[index].name);
    }
    feedback_.dof_count = static_cast<std::uint32_t>(dof_count_);
  }
  std::size_t dof_count() const noexcept override { return dof_count_; }
  std::string_view dof_name(std::size_t dof) const noexcept override {
    return dof < dof_count_ ? std::string_view(names_[dof]) : std::string_view{};
  }
  hal::Status set_position_targets(std::span<const double> /*targets_rad*/) noexcept override {
    return hal::Status::ok;
  }
  hal::Status close_with_torque_stop(double /*torque_limit_nm*/) noexcept override {
    return hal::Status::ok;
  }
  hal::Status hold() noexcept override { return hal::Status::ok; }
  hal::Status stop() noexcept override { return hal::Status::ok; }
  hal::Status read_feedback(firmware::HandFeedback& feedback) noexcept override {
    feedback = feedback_;
    return hal::Status::ok;
  }
  firmware::ActuatorHealth health() const noexcept override { return firmware::ActuatorHealth::ok; }

 private:
  std::size_t dof_count_;
  std::vector<std::string> names_;
  firmware::HandFeedback feedback_;
};

// A tracker reporting the same pose, freshly stamped, on every poll.
class StillTracker final : public firmware::WristTracker {
 public:
  explicit StillTracker(const hal::Clock& clock) : clock_(clock) {}
  hal::Status poll(hal::WristSample& newest) noexcept override {
    newest = {};
    newest.time_ns = clock_.now_ns();
    newest.position_m = {0.0, 0.0, -0.1};
    ++samples_;
    return hal::Status::ok;
  }
  firmware::TrackerCounters counters() const noexcept override { return {samples_, 0, 0}; }

 private:
  const hal::Clock& clock_;
  std::uint64_t samples_ = 0;
};

class NoButton final : public hal::CommandInput {
 public:
  hal::Status poll(hal::CommandEvent& /*event*/) noexcept override {
    return hal::Status::would_block;
  }
};

void print_distribution(const char* name, const firmware::DurationHistogram& histogram) {
  const firmware::DurationSummary summary = histogram.summary();
  auto us = [](std::int64_t nanoseconds) { return static_cast<double>(nanoseconds) * 1e-3; };
  std::printf("%s n=%llu min=%.1f mean=%.1f p50=%.1f p90=%.1f p99=%.1f p99.9=%.1f max=%.1f (us)\n",
              name, static_cast<unsigned long long>(summary.count), us(summary.min_ns),
              summary.mean_ns * 1e-3, us(histogram.percentile_ns(0.5)),
              us(histogram.percentile_ns(0.9)), us(summary.p99_ns), us(summary.p999_ns),
              us(summary.max_ns));
}

// cyclictest's histogram file layout: "%06d %06d" per bin, then the
// overflow count and the maximum as comment lines.
bool write_histogram(const std::string& path, const firmware::DurationHistogram& histogram) {
  std::FILE* file = std::fopen(path.c_str(), "w");
  if (file == nullptr) {
    return false;
  }
  const std::int64_t bin_us = histogram.bin_width_ns() / 1000;
  for (std::size_t index = 0; index < firmware::DurationHistogram::kBinCount; ++index) {
    if (histogram.bin_count(index) > 0) {
      std::fprintf(file, "%06lld %06llu\n", static_cast<long long>(index) * bin_us,
                   static_cast<unsigned long long>(histogram.bin_count(index)));
    }
  }
  std::fprintf(file, "# Histogram Overflows: %05llu\n# Max Latencies: %05lld\n",
               static_cast<unsigned long long>(histogram.overflow_count()),
               static_cast<long long>(histogram.max_ns() / 1000));
  return std::fclose(file) == 0;
}

void print_results(const firmware::ControllerConfig& config, const firmware::PeriodicDriver& driver,
                   const firmware::ThreadSpec& spec, const firmware::RtSetupReport& report,
                   bool wake_latency_held, double duration_s) {
  const firmware::CycleStats& stats = driver.stats();
  std::printf("handctl latency: %.0f Hz (period %.0f us), thread %.*s %s", config.rate_hz,
              static_cast<double>(driver.period_ns()) * 1e-3, static_cast<int>(spec.name.size()),
              spec.name.data(),
              spec.policy == firmware::SchedulingPolicy::fifo ? "SCHED_FIFO" : "SCHED_OTHER");
  if (spec.policy == firmware::SchedulingPolicy::fifo) {
    std::printf(" priority %d", spec.priority);
  }
  if (spec.cpu >= 0) {
    std::printf(" on CPU %d", spec.cpu);
  }
  std::printf(", %.1f s\n", duration_s);
  for (const std::string& failure : report.failures) {
    std::printf("best effort: %s\n", failure.c_str());
  }
  for (const std::string& note : report.notes) {
    std::printf("note: %s\n", note.c_str());
  }
  std::printf("cpu wake-up latency request (/dev/cpu_dma_latency = 0): %s\n",
              wake_latency_held ? "held" : "not held");
  std::printf("cycles=%llu overruns=%llu missed_releases=%llu\n",
              static_cast<unsigned long long>(stats.cycles),
              static_cast<unsigned long long>(stats.overruns),
              static_cast<unsigned long long>(stats.missed_releases));
  print_distribution("wake_latency", stats.wake_latency);
  print_distribution("compute", stats.compute);
}

// The RT loop on its thread for the duration, then its figures.
int measure(const firmware::ControllerConfig& config, const LatencyOptions& options) {
  drivers::PosixClock clock;
  StillHand hand(config);
  StillTracker tracker(clock);
  NoButton button;
  auto hand_box = std::make_unique<firmware::HandPoseBox>();
  auto snapshot_box = std::make_unique<firmware::SnapshotBox>();
  auto telemetry_box = std::make_unique<firmware::TelemetryBox>();
  auto log = std::make_unique<firmware::LogRing>();
  firmware::Lifecycle lifecycle(*log);
  auto loop = std::make_unique<firmware::ControlLoop>(
      config, firmware::ControlLoopPorts{hand, tracker, button, *hand_box, *snapshot_box,
                                         *telemetry_box, lifecycle, *log, nullptr, nullptr});
  auto driver = std::make_unique<firmware::PeriodicDriver>(
      clock, *loop, lifecycle, *log, config.rate_hz, config.watchdogs.max_overruns_per_s);
  lifecycle.configure(clock.now_ns());

  firmware::RtSetupReport report;
  firmware::lock_process_memory(report);
  firmware::CpuWakeLatencyRequest wake_latency;
  wake_latency.acquire(report);
  if (!report.ok() && !options.best_effort) {
    for (const std::string& failure : report.failures) {
      std::fprintf(stderr, "handctl latency: %s\n", failure.c_str());
    }
    std::fputs("handctl latency: real-time set-up failed (--best-effort to measure anyway)\n",
               stderr);
    return cli::kExitFailure;
  }
  lifecycle.arm(clock.now_ns());
  const firmware::ThreadSpec& spec =
      firmware::thread_spec(config.threads, firmware::ThreadRole::rt_loop);
  std::atomic<bool> stop{false};
  firmware::SpecifiedThread rt_thread;
  if (!rt_thread.start(
          spec, options.best_effort, [&] { driver->run(stop); }, report)) {
    for (const std::string& failure : report.failures) {
      std::fprintf(stderr, "handctl latency: %s\n", failure.c_str());
    }
    return cli::kExitFailure;
  }
  std::this_thread::sleep_for(std::chrono::duration<double>(options.duration_s));
  stop.store(true);
  rt_thread.join();
  munlockall();

  print_results(config, *driver, spec, report, wake_latency.held(), options.duration_s);
  if (!options.histogram_path.empty() &&
      !write_histogram(options.histogram_path, driver->stats().wake_latency)) {
    std::fprintf(stderr, "handctl latency: cannot write the histogram to '%s'\n",
                 options.histogram_path.c_str());
    return cli::kExitFailure;
  }
  return cli::kExitOk;
}

}  // namespace

int latency(std::span<const std::string_view> arguments) {
  LatencyOptions options;
  if (const std::optional<int> exit_code = parse_options(arguments, options)) {
    return *exit_code;
  }
  const firmware::ConfigResult loaded = firmware::load_config_file(options.config_path);
  if (!loaded.ok()) {
    std::fprintf(stderr, "handctl latency: %s\n", loaded.error.message().c_str());
    return cli::kExitUsage;
  }
  firmware::ControllerConfig config = *loaded.config;
  config.watchdogs.max_overruns_per_s = 1'000'000;  // measure overruns, never fault on them
  return measure(config, options);
}

}  // namespace tools
