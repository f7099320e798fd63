// handsim-pucks: the Barrett puck emulator on a real SocketCAN interface (and
// optionally the Flock tracker simulator on a pseudo-terminal), stepped on the
// real monotonic clock, as a separate process for the hardware-in-the-loop
// test (tests/hil): the real handctl talks to it over a kernel vcan0.
// A fault option makes one puck stop answering after a given time.
// --scenario adds a handsim scenario's scripted user (PucksScenario): its
// wrist drives the tracker, handsim's object physics stops the fingers, and
// it presses its keys on a uinput button that handctl reads through evdev.
#include <unistd.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <exception>
#include <fstream>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "cli/command_line.hpp"
#include "cli/validators.hpp"
#include "drivers/linux/posix_clock.hpp"
#include "drivers/linux/socketcan_bus.hpp"
#include "firmware/config_parser.hpp"
#include "firmware/key_names.hpp"
#include "hal/time_units.hpp"
#include "planner/models/ode_thread.hpp"
#include "sim/barrett_hand_emulator.hpp"
#include "sim/flock_tracker_simulator.hpp"
#include "sim/pty_serial_port.hpp"
#include "sim/pucks_scenario.hpp"
#include "sim/scenario_loader.hpp"
#include "sim/text_file_follower.hpp"
#include "sim/uinput_button.hpp"

namespace {

std::atomic<bool> g_stop_requested{false};
// SIGUSR1 silences the puck now: the test triggers the fault once the
// firmware is armed, however long its bring-up took on a slow guest.
std::atomic<bool> g_silence_requested{false};

extern "C" void on_pucks_stop_signal(int /*signal*/) {
  g_stop_requested.store(true);
}

extern "C" void on_silence_signal(int /*signal*/) {
  g_silence_requested.store(true);
}

struct Options {
  std::string can_interface;
  bool tracker = false;
  std::string tracker_link;  // a fixed path for the configuration to name
  std::optional<double> silent_after_s;
  std::size_t silent_puck = 0;  // 0..3 = F1, F2, F3, spread
  double duration_s = 0.0;      // 0: until SIGINT/SIGTERM
  // Scenario mode: all of these, and the tracker.
  std::string scenario_path;
  std::string config_path;
  std::string controller_log_path;
  std::string input_link;
  std::string report_path;
};

void add_scenario_options(CLI::App& app, Options& options, CLI::Option* tracker) {
  CLI::Option* scenario = app.add_option("--scenario", options.scenario_path,
                                         "a handsim scenario's scripted user drives the\n"
                                         "tracker, handsim's object physics stops the\n"
                                         "fingers (needs --config, --controller-log,\n"
                                         "--report and --tracker-pty)")
                              ->type_name("FILE");
  CLI::Option* config = app.add_option("--config", options.config_path,
                                       "the configuration handctl runs with (world,\nkeys, rate)")
                            ->type_name("FILE");
  CLI::Option* controller_log =
      app.add_option("--controller-log", options.controller_log_path,
                     "handctl's output, followed to see what the\nuser sees")
          ->type_name("FILE");
  CLI::Option* report = app.add_option("--report", options.report_path,
                                       "JSON: pre-shape, close, lift and the lift\ntest's verdict")
                            ->type_name("FILE");
  CLI::Option* input_link = app.add_option("--input-link", options.input_link,
                                           "make PATH a symbolic link to the user's\nuinput button")
                                ->type_name("PATH");
  scenario->needs(config)->needs(controller_log)->needs(report)->needs(tracker);
  for (CLI::Option* option : {config, controller_log, report, input_link}) {
    option->needs(scenario);
  }
}

// nullopt: parsed; else the exit code.
std::optional<int> parse_options(std::span<const std::string_view> arguments, Options& options) {
  cli::CommandLine command_line(
      "handsim-pucks",
      "The Barrett puck emulator (BH8-282 pucks 11..14) on a SocketCAN interface,\n"
      "and optionally the Flock of Birds simulator on a pseudo-terminal, stepped on\n"
      "the real clock until SIGINT/SIGTERM. SIGUSR1 makes the chosen puck stop\n"
      "answering at once.");
  CLI::App& app = command_line.app();
  const CLI::Validator seconds =
      cli::number("a number of seconds >= 0", [](double value) { return value >= 0.0; });
  app.add_option("--can", options.can_interface, "the SocketCAN interface the pucks sit on")
      ->required()
      ->type_name("IFACE");
  CLI::Option* tracker = app.add_flag("--tracker-pty", options.tracker,
                                      "also run the Flock of Birds simulator on a\n"
                                      "pseudo-terminal");
  app.add_option("--tracker-link", options.tracker_link,
                 "make PATH a symbolic link to that\npseudo-terminal")
      ->type_name("PATH");
  app.add_option_function<double>(
         "--silent-after", [&options](double after_s) { options.silent_after_s = after_s; },
         "the chosen puck stops answering S seconds\nafter start")
      ->type_name("S")
      ->check(seconds);
  app.add_option("--silent-puck", options.silent_puck,
                 "which puck: 0 F1 (default), 1 F2, 2 F3,\n3 spread")
      ->type_name("0..3")
      ->transform(cli::whole_number(0, 3));
  app.add_option("--duration-s", options.duration_s,
                 "stop after S seconds (default: until\nSIGINT/SIGTERM)")
      ->type_name("S")
      ->check(seconds);
  add_scenario_options(app, options, tracker);
  return command_line.parse(arguments);
}

// Without a scenario: the wrist held still 0.3 m in front of the
// transmitter (the run checks the device paths and the fault path only).
class StillWrist final : public sim::WristTrajectory {
 public:
  sim::TrackerPose sensor_pose_at(hal::TimeNs /*time_ns*/) const noexcept override {
    sim::TrackerPose pose;
    pose.position_m = {0.3, 0.0, 0.0};
    return pose;
  }
};

// Wall-clock time, the time base candump -L stamps frames with, so the test
// can place the fault in the CAN log.
double unix_time_s() {
  timespec now{};
  ::clock_gettime(CLOCK_REALTIME, &now);
  return static_cast<double>(now.tv_sec) + static_cast<double>(now.tv_nsec) * 1e-9;
}

// Scenario mode: the scripted user, its button, and handctl's output it reads.
struct ScenarioMode {
  firmware::ControllerConfig config;
  planner::models::OdeThreadScope ode;  // the object physics and the lift test use ODE
  std::unique_ptr<sim::PucksScenario> user;
  sim::UinputButton button;
  std::array<std::uint16_t, 2> keys{};  // close, open
  std::unique_ptr<sim::TextFileFollower> controller_log;
  hal::TimeNs next_log_poll_ns = 0;
  bool lift_reported = false;
};

// nullptr (the reason printed) when the files or the button cannot be had.
std::unique_ptr<ScenarioMode> start_scenario(const Options& options, const hal::Clock& clock) {
  auto mode = std::make_unique<ScenarioMode>();
  const firmware::ConfigResult loaded = firmware::load_config_file(options.config_path);
  if (!loaded.ok()) {
    std::fprintf(stderr, "handsim-pucks: %s\n", loaded.error.message().c_str());
    return nullptr;
  }
  mode->config = *loaded.config;
  try {
    const sim::Scenario scenario = sim::load_scenario_file(options.scenario_path);
    mode->user = std::make_unique<sim::PucksScenario>(scenario, mode->config, clock);
  } catch (const std::exception& problem) {
    std::fprintf(stderr, "handsim-pucks: %s\n", problem.what());
    return nullptr;
  }
  // The configuration's keys: the user presses what handctl listens for.
  const auto close_key = firmware::key_code_from_name(mode->config.input.close_key);
  const auto open_key = firmware::key_code_from_name(mode->config.input.open_key);
  if (!close_key || !open_key) {
    std::fprintf(stderr, "handsim-pucks: %s: input keys '%s'/'%s' unknown\n",
                 options.config_path.c_str(), mode->config.input.close_key.c_str(),
                 mode->config.input.open_key.c_str());
    return nullptr;
  }
  mode->keys = {*close_key, *open_key};
  std::string error;
  if (!mode->button.open(mode->keys, error)) {
    std::fprintf(stderr, "handsim-pucks: user button: %s\n", error.c_str());
    return nullptr;
  }
  if (!options.input_link.empty()) {
    ::unlink(options.input_link.c_str());
    if (::symlink(mode->button.event_device_path().c_str(), options.input_link.c_str()) != 0) {
      std::perror(("handsim-pucks: symlink " + options.input_link).c_str());
      return nullptr;
    }
  }
  mode->controller_log = std::make_unique<sim::TextFileFollower>(options.controller_log_path);
  std::printf("handsim-pucks: scripted user of %s, button %s%s%s\n", options.scenario_path.c_str(),
              mode->button.event_device_path().c_str(), options.input_link.empty() ? "" : " as ",
              options.input_link.c_str());
  return mode;
}

// The scripted user's turn after the devices stepped: it reads handctl's
// new log lines, looks at the hand and presses what is due.
void user_turn(ScenarioMode& mode, const sim::BarrettHandEmulator& hand, hal::TimeNs now_ns) {
  // Every 2 ms, not every 0.25 ms step: a person reacts no faster, and the
  // guest's one CPU is shared with handctl.
  constexpr hal::TimeNs kLogPollNs = 2'000'000;
  if (now_ns >= mode.next_log_poll_ns) {
    mode.next_log_poll_ns = now_ns + kLogPollNs;
    mode.controller_log->poll(
        [&](std::string_view line) { mode.user->read_controller_line(line); });
  }
  mode.user->after_step(now_ns, hand);
  while (const std::optional<hal::UserCommand> command = mode.user->poll_command()) {
    const bool close = *command == hal::UserCommand::close;
    if (!close && *command != hal::UserCommand::open) {
      continue;  // the scripted user presses only close and open
    }
    const bool sent = mode.button.press(close ? mode.keys[0] : mode.keys[1]);
    std::printf("handsim-pucks: user pressed %s at monotonic=%.6f unix=%.6f%s\n",
                close ? "close" : "open", hal::ns_to_seconds(now_ns), unix_time_s(),
                sent ? "" : " (uinput write failed)");
    std::fflush(stdout);
  }
  if (mode.user->lifted() && !mode.lift_reported) {
    mode.lift_reported = true;
    std::printf("handsim-pucks: user lifted the object at monotonic=%.6f unix=%.6f\n",
                hal::ns_to_seconds(now_ns), unix_time_s());
    std::fflush(stdout);
  }
}

// After the run: the lift test's verdict and the rest, as JSON.
bool write_scenario_report(ScenarioMode& mode, const std::string& path) {
  const nlohmann::json report = mode.user->finish();
  std::ofstream out(path);
  out << report.dump(1) << '\n';
  if (!out) {
    std::fprintf(stderr, "handsim-pucks: cannot write the report to '%s'\n", path.c_str());
    return false;
  }
  std::printf("handsim-pucks: grasp_held=%s report %s\n",
              report["grasp_held"].get<bool>() ? "true" : "false", path.c_str());
  return true;
}

void print_counters(const sim::BarrettHandEmulator& hand,
                    const std::optional<sim::FlockTrackerSimulator>& tracker) {
  const sim::BarrettEmulatorCounters& counters = hand.counters();
  std::printf(
      "handsim-pucks: frames_received=%llu replies_sent=%llu malformed=%llu ignored=%llu "
      "send_failures=%llu",
      static_cast<unsigned long long>(counters.frames_received),
      static_cast<unsigned long long>(counters.replies_sent),
      static_cast<unsigned long long>(counters.frames_malformed),
      static_cast<unsigned long long>(counters.frames_ignored),
      static_cast<unsigned long long>(counters.send_failures));
  if (tracker) {
    std::printf(" tracker_records=%llu tracker_commands=%llu",
                static_cast<unsigned long long>(tracker->counters().records_sent),
                static_cast<unsigned long long>(tracker->counters().commands));
  }
  std::printf("\n");
}

// Steps the devices on the monotonic clock until a signal or the duration.
void run_loop(const Options& options, drivers::PosixClock& clock, hal::TimeNs start_ns,
              sim::BarrettHandEmulator& hand, std::optional<sim::FlockTrackerSimulator>& tracker,
              ScenarioMode* scenario) {
  // 0.25 ms steps: HandSetup's enumeration waits only 1 ms for each GET STAT
  // reply (a real puck answers in about 0.1 ms), HandLink 10 ms for positions.
  constexpr hal::TimeNs kStepNs = 250'000;
  using hal::seconds_to_ns;
  const hal::TimeNs silent_at_ns =
      options.silent_after_s ? start_ns + seconds_to_ns(*options.silent_after_s) : -1;
  const hal::TimeNs end_ns =
      options.duration_s > 0.0 ? start_ns + seconds_to_ns(options.duration_s) : -1;
  bool silenced = false;
  hal::TimeNs next_ns = start_ns;
  while (!g_stop_requested.load()) {
    const hal::TimeNs now_ns = clock.now_ns();
    if (end_ns >= 0 && now_ns >= end_ns) {
      break;
    }
    if (!silenced &&
        (g_silence_requested.load() || (silent_at_ns >= 0 && now_ns >= silent_at_ns))) {
      hand.set_puck_silent(options.silent_puck, true);
      silenced = true;
      std::printf(
          "handsim-pucks: puck %zu (node %zu) silent from t=%.3fs monotonic=%.6f unix=%.6f\n",
          options.silent_puck, options.silent_puck + 11,
          static_cast<double>(now_ns - start_ns) * 1e-9, static_cast<double>(now_ns) * 1e-9,
          unix_time_s());
      std::fflush(stdout);
    }
    if (scenario != nullptr) {
      scenario->user->before_step(hand);
    }
    hand.step(now_ns);
    if (tracker) {
      tracker->step(now_ns);
    }
    if (scenario != nullptr) {
      user_turn(*scenario, hand, now_ns);
    }
    // Absolute deadlines; after a long preemption, resume from now rather
    // than replaying the missed steps in a burst.
    next_ns = std::max(next_ns + kStepNs, now_ns);
    clock.sleep_until_ns(next_ns);
  }
}

}  // namespace

int main(int argc, char** argv) {
  const std::span<char*> raw(argv, static_cast<std::size_t>(argc));
  const std::vector<std::string_view> arguments(raw.begin() + 1, raw.end());
  Options options;
  if (const std::optional<int> exit_code = parse_options(arguments, options)) {
    return *exit_code;
  }

  drivers::PosixClock clock;
  drivers::SocketCanBus bus(clock);
  std::string error;
  if (bus.open(options.can_interface, error) != hal::Status::ok) {
    std::fprintf(stderr, "handsim-pucks: CAN interface '%s': %s\n", options.can_interface.c_str(),
                 error.c_str());
    return 1;
  }
  // The models load before the pucks power up: on a slow guest this takes
  // seconds, which the emulated hand must not spend already running.
  std::unique_ptr<ScenarioMode> scenario;
  if (!options.scenario_path.empty()) {
    scenario = start_scenario(options, clock);
    if (!scenario) {
      return 1;
    }
  }
  const hal::TimeNs start_ns = clock.now_ns();
  sim::BarrettHandEmulator hand(bus, sim::BarrettEmulatorConfig{}, start_ns);
  if (scenario) {
    hand.set_contact_hook(&scenario->user->contact_hook());
  }

  StillWrist still_wrist;
  const sim::WristTrajectory& wrist =
      scenario ? scenario->user->wrist() : static_cast<const sim::WristTrajectory&>(still_wrist);
  sim::PtySerialPort pty;
  std::optional<sim::FlockTrackerSimulator> tracker;
  if (options.tracker) {
    if (pty.open() != hal::Status::ok) {
      std::fprintf(stderr, "handsim-pucks: pseudo-terminal: %s\n", pty.error_message().c_str());
      return 1;
    }
    if (!options.tracker_link.empty()) {
      ::unlink(options.tracker_link.c_str());
      if (::symlink(pty.slave_path().c_str(), options.tracker_link.c_str()) != 0) {
        std::perror(("handsim-pucks: symlink " + options.tracker_link).c_str());
        return 1;
      }
    }
    tracker.emplace(pty, wrist, sim::FlockTrackerConfig{});
    std::printf("handsim-pucks: tracker on %s%s%s\n", pty.slave_path().c_str(),
                options.tracker_link.empty() ? "" : " as ", options.tracker_link.c_str());
  }
  std::printf("handsim-pucks: BH8-282 pucks 11..14 on %s\n", options.can_interface.c_str());
  std::fflush(stdout);

  std::signal(SIGINT, on_pucks_stop_signal);
  std::signal(SIGTERM, on_pucks_stop_signal);
  std::signal(SIGUSR1, on_silence_signal);
  run_loop(options, clock, start_ns, hand, tracker, scenario.get());
  print_counters(hand, tracker);
  for (const std::string* link : {&options.tracker_link, &options.input_link}) {
    if (!link->empty()) {
      ::unlink(link->c_str());
    }
  }
  if (scenario && !write_scenario_report(*scenario, options.report_path)) {
    return 1;
  }
  return 0;
}
