// The hardware composition root of `handctl run`: configuration, the on-line
// planner, devices, hand bring-up, the logger thread, planner and RT threads
// (ControllerSession), status line per second, JSON report on exit.
#include "firmware/handctl_run.hpp"

#include <sys/mman.h>

#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <fstream>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "drivers/barrett/hand_link.hpp"
#include "drivers/barrett/hand_setup.hpp"
#include "drivers/flock/flock_tracker.hpp"
#include "drivers/linux/evdev_command_input.hpp"
#include "drivers/linux/posix_clock.hpp"
#include "drivers/linux/termios_serial_port.hpp"
#include "firmware/barrett_hand_actuator.hpp"
#include "firmware/config_parser.hpp"
#include "firmware/control_loop.hpp"
#include "firmware/controller_planner.hpp"
#include "firmware/controller_session.hpp"
#include "firmware/flock_wrist_tracker.hpp"
#include "firmware/key_names.hpp"
#include "firmware/logger_thread.hpp"
#include "firmware/periodic_driver.hpp"
#include "firmware/realtime_setup.hpp"
#include "tools/can_connection.hpp"

namespace firmware {

namespace {

std::atomic<bool> g_stop_requested{false};

extern "C" void on_stop_signal(int /*signal*/) {
  g_stop_requested.store(true);
}

struct RunOptions {
  std::string config_path;
  std::string report_path = "handctl-report.json";
  bool best_effort = false;
  double duration_s = 0.0;  // 0: until a signal or the shutdown command
};

void print_usage(std::FILE* stream) {
  std::fputs(
      "usage: handctl run --config FILE.yaml [--best-effort] [--report FILE.json]\n"
      "                   [--duration-s SECONDS]\n"
      "  --config FILE     the controller configuration (see /etc/handctl/handctl.yaml)\n"
      "  --best-effort     arm even if real-time set-up fails (the report says so)\n"
      "  --report FILE     where to write the JSON run report (default handctl-report.json)\n"
      "  --duration-s S    stop after S seconds (default: run until SIGINT/SIGTERM)\n",
      stream);
}

// nullopt: exit with the code in exit_code.
std::optional<RunOptions> parse_options(std::span<const std::string_view> arguments,
                                        int& exit_code) {
  RunOptions options;
  for (std::size_t index = 0; index < arguments.size(); ++index) {
    const std::string_view option = arguments[index];
    auto value = [&]() -> std::optional<std::string_view> {
      if (index + 1 >= arguments.size()) {
        std::fprintf(stderr, "handctl run: option '%.*s' needs a value\n",
                     static_cast<int>(option.size()), option.data());
        return std::nullopt;
      }
      return arguments[++index];
    };
    if (option == "--help" || option == "-h") {
      print_usage(stdout);
      exit_code = 0;
      return std::nullopt;
    }
    if (option == "--best-effort") {
      options.best_effort = true;
    } else if (option == "--config" || option == "--report" || option == "--duration-s") {
      const auto text = value();
      if (!text) {
        exit_code = 2;
        return std::nullopt;
      }
      if (option == "--config") {
        options.config_path = std::string(*text);
      } else if (option == "--report") {
        options.report_path = std::string(*text);
      } else {
        char* end = nullptr;
        const std::string number(*text);
        options.duration_s = std::strtod(number.c_str(), &end);
        if (end == number.c_str() || *end != '\0' || !(options.duration_s >= 0.0)) {
          std::fprintf(stderr,
                       "handctl run: option '--duration-s' must be a number of seconds >= 0, "
                       "got '%s'\n",
                       number.c_str());
          exit_code = 2;
          return std::nullopt;
        }
      }
    } else {
      std::fprintf(stderr, "handctl run: unknown option '%.*s'\n\n",
                   static_cast<int>(option.size()), option.data());
      print_usage(stderr);
      exit_code = 2;
      return std::nullopt;
    }
  }
  if (options.config_path.empty()) {
    std::fputs("handctl run: option '--config' is required\n\n", stderr);
    print_usage(stderr);
    exit_code = 2;
    return std::nullopt;
  }
  return options;
}

nlohmann::json summary_json(const DurationSummary& summary) {
  return {{"count", summary.count}, {"min", summary.min_ns},    {"mean", summary.mean_ns},
          {"p99", summary.p99_ns},  {"p99_9", summary.p999_ns}, {"max", summary.max_ns}};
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

}  // namespace

int handctl_run(std::span<const std::string_view> arguments) {
  int exit_code = 0;
  const std::optional<RunOptions> options = parse_options(arguments, exit_code);
  if (!options) {
    return exit_code;
  }
  const ConfigResult loaded = load_config_file(options->config_path);
  if (!loaded.ok()) {
    std::fprintf(stderr, "handctl run: %s\n", loaded.error.message().c_str());
    return 2;
  }
  const ControllerConfig& config = *loaded.config;

  drivers::PosixClock clock;
  auto log = std::make_unique<LogRing>();
  TransitionLog transitions;
  HandctlLogSink log_sink(transitions);
  Lifecycle lifecycle(*log);
  RtSetupReport rt_report;
  // First, so every return below drains and flushes the log (its destructor
  // stops it); a refused thread spec ends in the refusal to arm further down.
  LoggerThread logger(*log, log_sink, clock);
  logger.start(thread_spec(config.threads, ThreadRole::logger), options->best_effort, rt_report);

  // Models and planner memory first: a bad model is a configuration error
  // (exit 2) found before any device is touched.
  const auto planner_started = std::chrono::steady_clock::now();
  std::string error;
  std::unique_ptr<ControllerPlanner> planner = ControllerPlanner::build(config, clock, error);
  if (!planner) {
    std::fprintf(stderr, "handctl run: %s: %s\n", options->config_path.c_str(), error.c_str());
    return 2;
  }
  for (const std::string& warning : planner->object().warnings) {
    std::fprintf(stderr, "handctl run: object '%s': %s\n", config.object_mesh.c_str(),
                 warning.c_str());
  }
  std::printf(
      "handctl run: planner ready in %.1f s (hand %s, object %s, %zu tester%s)\n",
      std::chrono::duration<double>(std::chrono::steady_clock::now() - planner_started).count(),
      config.hand_model.c_str(), config.object_mesh.c_str(), planner->tester_count(),
      planner->tester_count() == 1 ? "" : "s");
  lock_process_memory(rt_report);
  CpuWakeLatencyRequest wake_latency;  // held until handctl exits
  wake_latency.acquire(rt_report);

  std::unique_ptr<hal::CanBus> can = tools::open_can_bus(config.can_interface, clock, error);
  if (!can) {
    std::fprintf(stderr, "handctl run: CAN interface '%s' (can.interface): %s\n",
                 config.can_interface.c_str(), error.c_str());
    return 1;
  }
  drivers::barrett::HandSetup setup(*can, clock);
  std::vector<drivers::barrett::NodeInfo> found;
  std::string problem;
  if (setup.bring_up(found, problem) != hal::Status::ok) {
    std::fprintf(stderr, "handctl run: hand on %s did not come up: %s\n",
                 config.can_interface.c_str(), problem.c_str());
    return 1;
  }
  if (setup.initialise_hand() != hal::Status::ok || setup.configure_hand() != hal::Status::ok) {
    std::fprintf(stderr, "handctl run: hand initialisation (HI) failed on %s\n",
                 config.can_interface.c_str());
    return 1;
  }
  drivers::barrett::HandLink link(*can, clock, setup.hand_table(), {});

  drivers::TermiosSerialPort serial;
  if (serial.open(config.tracker.port, error) != hal::Status::ok) {
    std::fprintf(stderr, "handctl run: tracker port '%s' (tracker.port): %s\n",
                 config.tracker.port.c_str(), error.c_str());
    return 1;
  }
  drivers::flock::TrackerConfig tracker_config;
  tracker_config.serial.baud = config.tracker.baud;
  tracker_config.format = config.tracker.format == "position-matrix"
                              ? drivers::flock::RecordFormat::position_matrix
                              : drivers::flock::RecordFormat::position_angles;
  tracker_config.conversion.range_in = config.tracker.range_in;
  drivers::flock::FlockTracker flock(serial, clock, tracker_config);
  if (flock.start() != hal::Status::ok) {
    std::fprintf(stderr, "handctl run: Flock of Birds on '%s' did not start streaming\n",
                 config.tracker.port.c_str());
    return 1;
  }

  drivers::KeyMap keys;
  keys.add(*key_code_from_name(config.input.close_key), hal::UserCommand::close);
  keys.add(*key_code_from_name(config.input.open_key), hal::UserCommand::open);
  drivers::EvdevCommandInput input(clock, keys);
  if (input.open(config.input.device, error) != hal::Status::ok) {
    std::fprintf(stderr, "handctl run: input device '%s' (input.device): %s\n",
                 config.input.device.c_str(), error.c_str());
    return 1;
  }

  BarrettHandActuator actuator(link, *can, setup.hand_table(), {});
  FlockWristTracker tracker(flock);
  auto session = std::make_unique<ControllerSession>(
      config, ControllerDevices{actuator, tracker, input}, *planner, clock, lifecycle, *log);

  if (!rt_report.ok() && !options->best_effort) {
    for (const std::string& failure : rt_report.failures) {
      std::fprintf(stderr, "handctl run: %s\n", failure.c_str());
    }
    std::fputs(
        "handctl run: refusing to arm without real-time set-up (--best-effort to override)\n",
        stderr);
    lifecycle.raise_fault(clock.now_ns(), TransitionReason::rt_setup_failed);
    return 1;
  }
  g_stop_requested.store(false);
  std::signal(SIGINT, on_stop_signal);
  std::signal(SIGTERM, on_stop_signal);
  if (!session->arm(options->best_effort, rt_report)) {
    for (const std::string& failure : rt_report.failures) {
      std::fprintf(stderr, "handctl run: %s\n", failure.c_str());
    }
    std::fputs(
        "handctl run: refusing to arm: the RT or planner threads could not start as specified\n",
        stderr);
    session->stop();
    link.send_stop();
    return 1;
  }
  for (const std::string& failure : rt_report.failures) {
    std::fprintf(stderr, "handctl run: best effort: %s\n", failure.c_str());
  }
  for (const std::string& note : rt_report.notes) {
    std::fprintf(stderr, "handctl run: note: %s\n", note.c_str());
  }
  std::printf("handctl run: armed at %.0f Hz on %s; planner running\n", config.rate_hz,
              config.can_interface.c_str());

  const auto started = std::chrono::steady_clock::now();
  auto next_status = started + std::chrono::seconds(1);
  while (!g_stop_requested.load() && !session->loop().shutdown_requested() &&
         lifecycle.state() != LifecycleState::shut_down) {
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
    const auto now = std::chrono::steady_clock::now();
    const double elapsed_s = std::chrono::duration<double>(now - started).count();
    if (now >= next_status) {
      if (const ControlTelemetry* telemetry = session->telemetry_box().read();
          telemetry != nullptr) {
        print_status(*telemetry, planner->counters(), elapsed_s);
      }
      next_status += std::chrono::seconds(1);
    }
    if (options->duration_s > 0.0 && elapsed_s >= options->duration_s) {
      break;
    }
  }
  const double armed_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  session->stop();   // RT thread first, then the planner threads
  link.send_stop();  // the loop is gone: leave the motors idle
  std::signal(SIGINT, SIG_DFL);
  std::signal(SIGTERM, SIG_DFL);
  const bool ended_in_fault = lifecycle.state() == LifecycleState::fault;
  lifecycle.shut_down(clock.now_ns());
  logger.stop();  // everything logged so far is written; transitions are complete
  munlockall();

  const ControlTelemetry& telemetry = session->loop().telemetry();
  const CycleStats& stats = session->cycle_stats();
  const PlannerCounters planner_counters = planner->counters();
  const planner::online::PlannerCountersSnapshot& pipeline = planner_counters.pipeline;
  const hal::CanCounters can_counters = can->counters();
  const drivers::barrett::HandLinkCounters& link_counters = link.counters();
  const nlohmann::json report = {
      {"command", "handctl run"},
      {"config", options->config_path},
      {"best_effort", options->best_effort},
      {"rt_setup_failures", rt_report.failures},
      {"rt_setup_notes", rt_report.notes},
      {"rate_hz", config.rate_hz},
      {"duration_s", armed_s},
      {"transitions", transitions.entries},
      {"transitions_not_kept", transitions.not_kept},
      {"final_interaction_state", to_string(telemetry.interaction)},
      {"ended_in_fault", ended_in_fault},
      {"fault_reason",
       ended_in_fault ? std::string(to_string(lifecycle.fault_reason())) : std::string()},
      {"cycles", stats.cycles},
      {"overruns", stats.overruns},
      {"missed_releases", stats.missed_releases},
      {"wake_latency_ns", summary_json(stats.wake_latency.summary())},
      {"compute_ns", summary_json(stats.compute.summary())},
      {"close_commands", telemetry.close_commands},
      {"last_close_latency_ns", telemetry.last_close_latency_ns},
      {"planner",
       {{"hand", config.hand_model},
        {"object", config.object_mesh},
        {"tester_threads", planner->tester_count()},
        {"stage1_evals", planner_counters.stage1_evaluations},
        {"stage1_steps", pipeline.stage1_steps},
        {"retargets", pipeline.retargets},
        {"candidates_queued", pipeline.candidates_queued},
        {"candidates_dropped", pipeline.candidates_dropped},
        {"stage2_closings", pipeline.stage2_closings},
        {"stage2_capped", pipeline.stage2_capped},
        {"idle_search_steps", pipeline.idle_search_steps},
        {"idle_search_closings", pipeline.idle_search_closings},
        {"solutions", pipeline.stage2_accepted},
        {"snapshots_published", pipeline.snapshots_published},
        {"time_to_first_solution_s",
         pipeline.first_solution_ns >= 0
             ? nlohmann::json(1e-9 *
                              static_cast<double>(pipeline.first_solution_ns - pipeline.started_ns))
             : nlohmann::json(nullptr)},
        {"solutions_seen_by_loop", telemetry.solution_count},
        {"stalled_at_end", telemetry.planner_stalled}}},
      {"can",
       {{"frames_tx", can_counters.frames_tx},
        {"frames_rx", can_counters.frames_rx},
        {"tx_dropped", can_counters.tx_dropped},
        {"rx_overflows", can_counters.rx_overflows},
        {"error_frames", can_counters.error_frames},
        {"bus_off_events", can_counters.bus_off_events},
        {"error_passive_events", can_counters.error_passive_events},
        {"hand_replies", link_counters.position_replies},
        {"hand_unexpected_frames", link_counters.unexpected_frames},
        {"hand_send_failures", link_counters.send_failures},
        {"hand_reply_timeouts", link_counters.reply_timeouts}}},
      {"tracker",
       {{"samples", telemetry.tracker.samples},
        {"rejected_bytes", telemetry.tracker.rejected_bytes},
        {"out_of_range", telemetry.tracker.out_of_range}}},
      {"rejected_targets", telemetry.rejected_targets},
      {"log_records_dropped", log->dropped()},
      {"log_records_written", logger.counters().records_written},
  };
  std::ofstream file(options->report_path);
  file << report.dump(2) << '\n';
  if (!file) {
    std::fprintf(stderr, "handctl run: cannot write the report to '%s'\n",
                 options->report_path.c_str());
    return 1;
  }
  std::printf("handctl run: report written to %s\n", options->report_path.c_str());
  return 0;
}

}  // namespace firmware
