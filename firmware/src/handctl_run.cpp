// The hardware composition root of `handctl run`: options, configuration,
// the Linux devices (SocketCAN, termios, evdev, POSIX clock) handed to the
// ControllerAssembly (planner, bring-up, drivers, session), the logger
// thread, a status line per second, the JSON report on exit and, with
// --html, the HTML session report (firmware/handctl_report.hpp).
#include "firmware/handctl_run.hpp"

#include <sys/mman.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <exception>
#include <fstream>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "cli/command_line.hpp"
#include "cli/validators.hpp"
#include "drivers/linux/evdev_command_input.hpp"
#include "drivers/linux/evdev_posture_channel.hpp"
#include "drivers/linux/posix_clock.hpp"
#include "drivers/linux/termios_serial_port.hpp"
#include "firmware/config_parser.hpp"
#include "firmware/controller_assembly.hpp"
#include "firmware/controller_report.hpp"
#include "firmware/handctl_report.hpp"
#include "firmware/key_names.hpp"
#include "firmware/logger_thread.hpp"
#include "firmware/realtime_setup.hpp"
#include "planner/report/report_data.hpp"
#include "tools/can_connection.hpp"

namespace firmware {

namespace {

std::atomic<bool> g_stop_requested{false};

// The empty file check_page_path() created for --html: removed on every
// return that wrote no page (a failed bring-up, a refused arm, a page that
// could not be written), so no blank page is left behind.
struct PagePlaceholder {
  std::string path;  // empty: nothing created
  bool written = false;
  PagePlaceholder() = default;
  PagePlaceholder(const PagePlaceholder&) = delete;
  PagePlaceholder& operator=(const PagePlaceholder&) = delete;
  ~PagePlaceholder() {
    if (!written && !path.empty()) {
      std::remove(path.c_str());
    }
  }
};

// How often the control thread looks for a stop request.
constexpr std::chrono::milliseconds kStopPollPeriod{50};

// (A C-linkage name is one name program-wide, anonymous namespace or not:
// handsim-pucks has its own handler under another name.)
extern "C" void on_handctl_stop_signal(int /*signal*/) {
  g_stop_requested.store(true);
}

struct RunOptions {
  std::string config_path;
  std::string report_path = "handctl-report.json";
  std::string html_path;  // empty: no HTML report
  bool best_effort = false;
  double duration_s = 0.0;  // 0: until a signal or the shutdown command
  bool count_allocations = false;
};

// nullopt: parsed; else the exit code.
std::optional<int> parse_options(std::span<const std::string_view> arguments, RunOptions& options) {
  cli::CommandLine command_line(
      "handctl run",
      "Runs the controller on the real hand: the configuration's CAN bus, tracker\n"
      "port and button; a status line per second, the JSON report on exit.");
  CLI::App& app = command_line.app();
  app.add_option("--config", options.config_path,
                 "the controller configuration\n(see /etc/handctl/handctl.yaml)")
      ->required()
      ->type_name("FILE.yaml");
  app.add_flag("--best-effort", options.best_effort,
               "arm even if real-time set-up fails\n(the report says so)");
  app.add_option("--report", options.report_path,
                 "where to write the JSON run report\n(default handctl-report.json)")
      ->type_name("FILE.json");
  app.add_option("--html", options.html_path,
                 "also write the HTML session report: a 3-D\n"
                 "replay and plots in one self-contained page")
      ->type_name("FILE.html");
  app.add_option("--duration-s", options.duration_s,
                 "stop after SECONDS\n(default: run until SIGINT/SIGTERM)")
      ->type_name("SECONDS")
      ->check(cli::number("a number of seconds >= 0", [](double value) { return value >= 0.0; }));
  app.add_flag("--count-allocations", options.count_allocations,
               "count the RT thread's heap allocations\n"
               "after arming (report key\n"
               "allocations_after_arm; DESIGN.md section 5)");
  return command_line.parse(arguments);
}

// Lifecycle and interaction transitions, for the run report; bounded so a
// long run that flickers cannot grow the report without limit.
struct TransitionLog {
  static constexpr std::size_t kMaxEntries = 1000;
  nlohmann::json entries = nlohmann::json::array();
  std::uint64_t not_kept = 0;
};

// The logger thread's sink: "log ..." lines on stderr, and the transitions
// kept for the report (read by the control thread after the logger stopped).
class HandctlLogSink final : public LogSink {
 public:
  explicit HandctlLogSink(TransitionLog& transitions) : transitions_(transitions) {}

  void write(const LogRecord& record, std::string_view line) override {
    std::fprintf(stderr, "log %.*s\n", static_cast<int>(line.size()), line.data());
    if (record.event == LogEvent::lifecycle_transition ||
        record.event == LogEvent::interaction_transition) {
      if (transitions_.entries.size() < TransitionLog::kMaxEntries) {
        transitions_.entries.push_back({{"time_ns", record.time_ns}, {"log", std::string(line)}});
      } else {
        ++transitions_.not_kept;
      }
    }
  }
  // stderr is unbuffered; the flush still matters when it is redirected
  // through a buffered stream by the service manager.
  void flush() override { std::fflush(stderr); }

 private:
  TransitionLog& transitions_;
};

void print_status(const ControlTelemetry& telemetry, const PlannerCounters& planner,
                  double elapsed_s) {
  std::printf(
      "t=%.0fs state=%.*s interaction=%.*s tracker=%s solutions=%u best_distance=%s "
      "overruns=%llu compute_max=%.1fus planner: evals=%llu closings=%llu accepted=%llu\n",
      elapsed_s, static_cast<int>(to_string(telemetry.lifecycle).size()),
      to_string(telemetry.lifecycle).data(),
      static_cast<int>(to_string(telemetry.interaction).size()),
      to_string(telemetry.interaction).data(), telemetry.tracker_ok ? "ok" : "silent",
      telemetry.solution_count,
      telemetry.has_selection ? std::to_string(telemetry.selected_distance).c_str() : "-",
      static_cast<unsigned long long>(telemetry.overruns),
      static_cast<double>(telemetry.max_compute_ns) * 1e-3,
      static_cast<unsigned long long>(planner.stage1_evaluations),
      static_cast<unsigned long long>(planner.pipeline.stage2_closings),
      static_cast<unsigned long long>(planner.pipeline.stage2_accepted));
  std::fflush(stdout);
}

// The Linux devices of the configuration; a failure names the key (exit 1).
struct LinuxDevices {
  std::unique_ptr<hal::CanBus> can;
  drivers::TermiosSerialPort serial;
  std::optional<drivers::EvdevCommandInput> input;
  std::optional<drivers::EvdevPostureChannel> posture;  // posture_channel.device

  hal::PostureChannelInput* posture_channel() noexcept { return posture ? &*posture : nullptr; }

  bool open(const ControllerConfig& config, hal::Clock& clock) {
    std::string error;
    can = tools::open_can_bus(config.can_interface, clock, error);
    if (!can) {
      std::fprintf(stderr, "handctl run: CAN interface '%s' (can.interface): %s\n",
                   config.can_interface.c_str(), error.c_str());
      return false;
    }
    if (serial.open(config.tracker.port, error) != hal::Status::ok) {
      std::fprintf(stderr, "handctl run: tracker port '%s' (tracker.port): %s\n",
                   config.tracker.port.c_str(), error.c_str());
      return false;
    }
    drivers::KeyMap keys;
    keys.add(*key_code_from_name(config.input.close_key), hal::UserCommand::close);
    keys.add(*key_code_from_name(config.input.open_key), hal::UserCommand::open);
    input.emplace(clock, keys);
    if (input->open(config.input.device, error) != hal::Status::ok) {
      std::fprintf(stderr, "handctl run: input device '%s' (input.device): %s\n",
                   config.input.device.c_str(), error.c_str());
      return false;
    }
    const PostureChannelConfig& channels = config.posture_channel;
    if (channels.enabled && !channels.device.empty()) {
      std::array<drivers::EvdevAxis, hal::kMaxPostureChannels> axes{};
      for (std::size_t c = 0; c < channels.channel_count; ++c) {
        axes[c].code = *abs_axis_code_from_name(channels.channels[c].axis);  // parser checked
      }
      posture.emplace(clock,
                      std::span<const drivers::EvdevAxis>(axes.data(), channels.channel_count));
      if (posture->open(channels.device, error) != hal::Status::ok) {
        std::fprintf(stderr,
                     "handctl run: posture channel device '%s' (posture_channel.device): %s\n",
                     channels.device.c_str(), error.c_str());
        return false;
      }
    }
    return true;
  }
};

void print_failures(const RtSetupReport& report, const char* prefix) {
  for (const std::string& failure : report.failures) {
    std::fprintf(stderr, "handctl run: %s%s\n", prefix, failure.c_str());
  }
}

// Armed until a signal, the shutdown command or the duration; returns the
// armed time in seconds. Samples the HTML report (if any) on its period.
double run_until_stopped(ControllerAssembly& assembly, const RunOptions& options,
                         HandctlReport* html) {
  using Clock = std::chrono::steady_clock;
  const auto started = Clock::now();
  auto next_status = started + std::chrono::seconds(1);
  auto next_sample = started;
  ControllerSession& session = assembly.session();
  while (!g_stop_requested.load() && !session.loop().shutdown_requested() &&
         assembly.lifecycle().state() != LifecycleState::shut_down) {
    const auto wake = html != nullptr ? std::min(next_sample, Clock::now() + kStopPollPeriod)
                                      : Clock::now() + kStopPollPeriod;
    std::this_thread::sleep_until(wake);
    const auto now = Clock::now();
    const double elapsed_s = std::chrono::duration<double>(now - started).count();
    if (html != nullptr && now >= next_sample) {
      html->sample(elapsed_s, session, assembly.planner().counters().pipeline.stage2_closings);
      const auto period = std::chrono::duration_cast<Clock::duration>(
          std::chrono::duration<double>(html->period_s()));
      next_sample += period;
      if (next_sample < now) {
        next_sample = now + period;  // late (the machine was busy): no burst to catch up
      }
    }
    if (now >= next_status) {
      if (const ControlTelemetry* telemetry = session.telemetry_box().read();
          telemetry != nullptr) {
        print_status(*telemetry, assembly.planner().counters(), elapsed_s);
      }
      next_status += std::chrono::seconds(1);
    }
    if (options.duration_s > 0.0 && elapsed_s >= options.duration_s) {
      break;
    }
  }
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
}

// Refuses (exit 1) without real-time set-up unless best effort, else arms.
bool arm_or_refuse(ControllerAssembly& assembly, const RunOptions& options,
                   RtSetupReport& rt_report, hal::Clock& clock) {
  if (!rt_report.ok() && !options.best_effort) {
    print_failures(rt_report, "");
    std::fputs(
        "handctl run: refusing to arm without real-time set-up (--best-effort to override)\n",
        stderr);
    assembly.lifecycle().raise_fault(clock.now_ns(), TransitionReason::rt_setup_failed);
    return false;
  }
  if (!assembly.arm(options.best_effort, rt_report)) {
    print_failures(rt_report, "");
    std::fputs(
        "handctl run: refusing to arm: the RT or planner threads could not start as specified\n",
        stderr);
    assembly.stop();
    return false;
  }
  print_failures(rt_report, "best effort: ");
  for (const std::string& note : rt_report.notes) {
    std::fprintf(stderr, "handctl run: note: %s\n", note.c_str());
  }
  return true;
}

int write_report(ControllerReport controller, const RunOptions& options,
                 const RtSetupReport& rt_report, const TransitionLog& transitions,
                 const LoggerThread& logger, double armed_s, const HandctlReport* html,
                 const ControllerPlanner& planner) {
  controller.setup_failures = rt_report.failures;
  controller.setup_notes = rt_report.notes;
  nlohmann::json report = controller_report_json(controller);
  report["command"] = "handctl run";
  report["config"] = options.config_path;
  report["best_effort"] = options.best_effort;
  report["duration_s"] = armed_s;
  report["transitions"] = transitions.entries;
  report["transitions_not_kept"] = transitions.not_kept;
  report["log"]["records_written"] = logger.counters().records_written;
  std::ofstream file(options.report_path);
  file << report.dump(2) << '\n';
  if (!file) {
    std::fprintf(stderr, "handctl run: cannot write the report to '%s'\n",
                 options.report_path.c_str());
    return 1;
  }
  std::printf("handctl run: report written to %s\n", options.report_path.c_str());
  if (html != nullptr) {
    try {
      html->write(options.html_path, planner.hand(), planner.object(), options.config_path, report);
    } catch (const std::exception& error) {
      std::fprintf(stderr, "handctl run: cannot write the HTML report: %s\n", error.what());
      return 1;
    }
    std::printf("handctl run: HTML report written to %s\n", options.html_path.c_str());
  }
  return 0;
}

}  // namespace

int handctl_run(std::span<const std::string_view> arguments,
                ThreadAllocationCounter thread_allocations) {
  RunOptions options;
  if (const std::optional<int> exit_code = parse_options(arguments, options)) {
    return *exit_code;
  }
  const ConfigResult loaded = load_config_file(options.config_path);
  if (!loaded.ok()) {
    std::fprintf(stderr, "handctl run: %s\n", loaded.error.message().c_str());
    return 2;
  }
  const ControllerConfig& config = *loaded.config;
  if (options.count_allocations && thread_allocations == nullptr) {
    std::fputs("handctl run: --count-allocations: this build has no allocation counter\n", stderr);
    return 2;
  }
  std::optional<HandctlReport> html;
  PagePlaceholder placeholder;
  if (!options.html_path.empty()) {
    try {
      if (planner::report::check_page_path(options.html_path)) {
        placeholder.path = options.html_path;
      }
    } catch (const std::invalid_argument& error) {
      std::fprintf(stderr, "handctl run: --html: %s\n", error.what());
      return 2;
    }
    html.emplace();  // its samples allocated now, before arming
  }

  drivers::PosixClock clock;
  AssemblyOptions assembly_options;
  assembly_options.measurement.thread_allocations =
      options.count_allocations ? thread_allocations : nullptr;
  // Models and planner memory first: a bad model is a configuration error
  // (exit 2) found before any device is touched.
  const auto planner_started = std::chrono::steady_clock::now();
  std::string error;
  std::unique_ptr<ControllerAssembly> assembly =
      ControllerAssembly::create(config, clock, assembly_options, error);
  if (!assembly) {
    std::fprintf(stderr, "handctl run: %s: %s\n", options.config_path.c_str(), error.c_str());
    return 2;
  }
  ControllerPlanner& planner = assembly->planner();
  for (const std::string& warning : planner.object().warnings) {
    std::fprintf(stderr, "handctl run: object '%s': %s\n", config.object_mesh.c_str(),
                 warning.c_str());
  }
  std::printf(
      "handctl run: planner ready in %.1f s (hand %s, object %s, %zu tester%s)\n",
      std::chrono::duration<double>(std::chrono::steady_clock::now() - planner_started).count(),
      config.hand_model.c_str(), config.object_mesh.c_str(), planner.tester_count(),
      planner.tester_count() == 1 ? "" : "s");

  TransitionLog transitions;
  HandctlLogSink log_sink(transitions);
  RtSetupReport rt_report;
  // Before any device, so every return below drains and flushes the log (its
  // destructor stops it); a refused thread spec ends in the refusal to arm.
  LoggerThread logger(assembly->log(), log_sink, clock);
  logger.start(thread_spec(config.threads, ThreadRole::logger), options.best_effort, rt_report);
  lock_process_memory(rt_report);
  CpuWakeLatencyRequest wake_latency;  // held until handctl exits
  wake_latency.acquire(rt_report);

  LinuxDevices devices;
  if (!devices.open(config, clock)) {
    return 1;
  }
  if (!assembly->bring_up(
          {devices.can.get(), nullptr, devices.serial, *devices.input, devices.posture_channel()},
          clock, error)) {
    std::fprintf(stderr, "handctl run: %s\n", error.c_str());
    return 1;
  }
  g_stop_requested.store(false);
  std::signal(SIGINT, on_handctl_stop_signal);
  std::signal(SIGTERM, on_handctl_stop_signal);
  if (!arm_or_refuse(*assembly, options, rt_report, clock)) {
    return 1;
  }
  std::printf("handctl run: armed at %.0f Hz on %s; planner running\n", config.rate_hz,
              config.can_interface.c_str());
  HandctlReport* html_report = html ? &*html : nullptr;
  const double armed_s = run_until_stopped(*assembly, options, html_report);
  assembly->stop();  // RT thread, planner threads, motors idle
  if (html_report != nullptr) {
    html_report->finish(assembly->session().cycle_stats());
  }
  std::signal(SIGINT, SIG_DFL);
  std::signal(SIGTERM, SIG_DFL);
  ControllerReport at_stop = assembly->report();  // before shut-down: a fault is kept
  assembly->lifecycle().shut_down(clock.now_ns());
  logger.stop();  // everything logged so far is written; transitions are complete
  munlockall();
  const int exit_code = write_report(std::move(at_stop), options, rt_report, transitions, logger,
                                     armed_s, html_report, planner);
  placeholder.written = exit_code == 0 && html_report != nullptr;
  return exit_code;
}

}  // namespace firmware
