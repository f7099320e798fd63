// handctl tracker-echo: opens the Flock of Birds, starts streaming and prints
// one line (or JSON object) per record, then the parser counters. With
// --no-init it sends nothing and only parses what arrives.
#include <array>
#include <csignal>
#include <cstdio>
#include <optional>
#include <string>

#include "cli/command_line.hpp"
#include "cli/validators.hpp"
#include "drivers/flock/flock_tracker.hpp"
#include "drivers/linux/posix_clock.hpp"
#include "drivers/linux/termios_serial_port.hpp"
#include "tools/tools.hpp"

namespace tools {
namespace {

volatile std::sig_atomic_t g_interrupted = 0;

void on_interrupt(int) {
  g_interrupted = 1;
}

struct EchoOptions {
  std::string port_path;
  drivers::flock::TrackerConfig config;
  std::uint64_t count = 0;  // 0: until the port closes, a timeout or Ctrl-C
  double timeout_s = 5.0;
  bool no_init = false;
  bool json = false;
};

// nullopt: parsed; else the exit code.
std::optional<int> parse_options(std::span<const std::string_view> arguments,
                                 EchoOptions& options) {
  cli::CommandLine command_line(
      "handctl tracker-echo",
      "Prints 't_s x_m y_m z_m roll_rad pitch_rad yaw_rad' per record (or JSON with\n"
      "position_m and angles_rad in the Flock's Z, Y, X order), then the counters.\n"
      "Stops after --count records, when the port closes, after --timeout-s without\n"
      "a record, or on Ctrl-C. 8 data bits, no parity.");
  CLI::App& app = command_line.app();
  drivers::flock::TrackerConfig& config = options.config;
  app.add_option("--port", options.port_path, "the tracker's serial port")
      ->required()
      ->type_name("DEVICE");
  app.add_option("--baud", config.serial.baud, "baud rate (default 38400)")
      ->type_name("B")
      ->transform(cli::whole_number())
      ->check(cli::text_check(
          "one of 1200 2400 4800 9600 19200 38400 57600 115200", [](const std::string& text) {
            const auto baud = cli::parse_whole_number(text);
            return baud && *baud <= 115200 &&
                   drivers::is_supported_baud(static_cast<std::uint32_t>(*baud));
          }));
  cli::add_choice(app, "--stop-bits", config.serial.stop_bits,
                  {{"1", std::uint8_t{1}}, {"2", std::uint8_t{2}}}, "stop bits (default 2)");
  cli::add_choice(app, "--format", config.format,
                  {{"position-angles", drivers::flock::RecordFormat::position_angles},
                   {"position-matrix", drivers::flock::RecordFormat::position_matrix}},
                  "the record format to ask for (default position-angles)");
  app.add_option("--range-in", config.conversion.range_in,
                 "the transmitter's range in inches (default 36)")
      ->type_name("36|72|144")
      ->check(cli::number("36, 72 or 144", drivers::flock::is_valid_range_in));
  app.add_option("--count", options.count, "stop after N records (default 0: no limit)")
      ->type_name("N")
      ->transform(cli::whole_number());
  app.add_option("--timeout-s", options.timeout_s, "give up after S s without a record (default 5)")
      ->type_name("S")
      ->check(cli::number("a number of seconds > 0", [](double value) { return value > 0.0; }));
  app.add_flag("--no-init", options.no_init, "send nothing, only parse what arrives");
  app.add_flag("--json", options.json, "one JSON object per record");
  return command_line.parse(arguments);
}

void print_pose(const drivers::flock::TimedPose& timed, hal::TimeNs start_ns, bool json) {
  const double t_s = static_cast<double>(timed.time_ns - start_ns) * 1e-9;
  const auto& p = timed.pose.position_m;
  const auto& zyx = timed.pose.zyx_angles_rad;
  if (json) {
    std::printf("{\"t_s\":%.6f,\"position_m\":[%.6f,%.6f,%.6f],\"angles_rad\":[%.6f,%.6f,%.6f]}\n",
                t_s, p[0], p[1], p[2], zyx[0], zyx[1], zyx[2]);
  } else {
    // roll about X, pitch about Y, yaw about Z.
    std::printf("%.6f %.6f %.6f %.6f %.6f %.6f %.6f\n", t_s, p[0], p[1], p[2], zyx[2], zyx[1],
                zyx[0]);
  }
  std::fflush(stdout);
}

void print_counters(const drivers::flock::TrackerCounters& counters, bool json) {
  if (json) {
    std::printf(
        "{\"counters\":{\"records\":%llu,\"resyncs\":%llu,\"bytes_dropped\":%llu,"
        "\"read_errors\":%llu,\"write_errors\":%llu}}\n",
        static_cast<unsigned long long>(counters.parser.records),
        static_cast<unsigned long long>(counters.parser.resyncs),
        static_cast<unsigned long long>(counters.parser.bytes_dropped),
        static_cast<unsigned long long>(counters.read_errors),
        static_cast<unsigned long long>(counters.write_errors));
  } else {
    std::printf(
        "# records %llu resyncs %llu bytes_dropped %llu read_errors %llu write_errors %llu\n",
        static_cast<unsigned long long>(counters.parser.records),
        static_cast<unsigned long long>(counters.parser.resyncs),
        static_cast<unsigned long long>(counters.parser.bytes_dropped),
        static_cast<unsigned long long>(counters.read_errors),
        static_cast<unsigned long long>(counters.write_errors));
  }
}

// Starts streaming (or only listens, --no-init), reporting each start-up
// step that failed; a missing modem line is a note, not a failure.
hal::Status start_tracker(drivers::flock::FlockTracker& tracker, const EchoOptions& options) {
  if (options.no_init) {
    return tracker.start_listen_only();
  }
  const std::string& device = options.port_path;
  return tracker.start([&device](std::string_view step, hal::Status status) {
    if (status == hal::Status::not_supported) {
      std::fprintf(stderr,
                   "handctl tracker-echo: %.*s: not supported on %s (no modem lines, e.g. a "
                   "pseudo-terminal); continuing without the reset\n",
                   static_cast<int>(step.size()), step.data(), device.c_str());
    } else if (status != hal::Status::ok) {
      std::fprintf(stderr, "handctl tracker-echo: %.*s on %s failed: %.*s\n",
                   static_cast<int>(step.size()), step.data(), device.c_str(),
                   static_cast<int>(hal::to_string(status).size()), hal::to_string(status).data());
    }
  });
}

// Prints records until --count, --timeout-s without one, the port closing or
// a signal; returns how many it printed, exit_code set to 1 on a read error.
std::uint64_t echo_records(drivers::flock::FlockTracker& tracker, hal::Clock& clock,
                           const EchoOptions& options, int& exit_code) {
  const std::string& device = options.port_path;
  const std::uint64_t count = options.count;
  const hal::TimeNs start_ns = clock.now_ns();
  hal::TimeNs last_record_ns = start_ns;
  const auto timeout_ns = static_cast<hal::TimeNs>(options.timeout_s * 1e9);
  std::array<drivers::flock::TimedPose, 16> poses{};
  std::uint64_t printed = 0;
  while (g_interrupted == 0 && (count == 0 || printed < count)) {
    std::size_t got = 0;
    const hal::Status status = tracker.poll_all(poses, got);
    for (std::size_t i = 0; i < got && (count == 0 || printed < count); ++i) {
      print_pose(poses[i], start_ns, options.json);
      ++printed;
      last_record_ns = poses[i].time_ns;
    }
    if (status == hal::Status::closed) {
      std::fprintf(stderr, "handctl tracker-echo: %s closed\n", device.c_str());
      break;
    }
    if (status != hal::Status::ok && status != hal::Status::would_block) {
      std::fprintf(stderr, "handctl tracker-echo: reading %s failed: %.*s\n", device.c_str(),
                   static_cast<int>(hal::to_string(status).size()), hal::to_string(status).data());
      exit_code = cli::kExitFailure;
      break;
    }
    if (got == 0) {
      if (clock.now_ns() - last_record_ns > timeout_ns) {
        std::fprintf(stderr, "handctl tracker-echo: no record for %.1f s on %s\n",
                     options.timeout_s, device.c_str());
        break;
      }
      (void)clock.sleep_until_ns(clock.now_ns() + 1'000'000);
    }
  }
  return printed;
}

}  // namespace

int tracker_echo(std::span<const std::string_view> arguments) {
  EchoOptions options;
  if (const std::optional<int> exit_code = parse_options(arguments, options)) {
    return *exit_code;
  }
  drivers::TermiosSerialPort port;
  std::string error;
  if (port.open(options.port_path, error) != hal::Status::ok) {
    std::fprintf(stderr, "handctl tracker-echo: %s\n", error.c_str());
    return cli::kExitFailure;
  }
  drivers::PosixClock clock;
  drivers::flock::FlockTracker tracker(port, clock, options.config);
  if (start_tracker(tracker, options) != hal::Status::ok) {
    std::fprintf(stderr, "handctl tracker-echo: could not start the tracker on %s\n",
                 options.port_path.c_str());
    return cli::kExitFailure;
  }
  std::signal(SIGINT, on_interrupt);
  std::signal(SIGTERM, on_interrupt);
  int exit_code = cli::kExitOk;
  const std::uint64_t printed = echo_records(tracker, clock, options, exit_code);
  if (!options.no_init) {
    (void)tracker.stop();
  }
  print_counters(tracker.counters(), options.json);
  if (options.count > 0 && printed < options.count) {
    std::fprintf(stderr, "handctl tracker-echo: %llu of %llu records\n",
                 static_cast<unsigned long long>(printed),
                 static_cast<unsigned long long>(options.count));
    exit_code = cli::kExitFailure;
  }
  return exit_code;
}

}  // namespace tools
