// handctl tracker-echo: opens the Flock of Birds, starts streaming and prints
// one line (or JSON object) per record, then the parser counters. With
// --no-init it sends nothing and only parses what arrives.
#include <array>
#include <csignal>
#include <cstdio>
#include <string>

#include "drivers/flock/flock_tracker.hpp"
#include "drivers/linux/posix_clock.hpp"
#include "drivers/linux/termios_serial_port.hpp"
#include "tools/command_line.hpp"
#include "tools/tools.hpp"

namespace tools {
namespace {

volatile std::sig_atomic_t g_interrupted = 0;

void on_interrupt(int) {
  g_interrupted = 1;
}

constexpr std::string_view kUsage =
    "usage: handctl tracker-echo --port DEVICE [--baud B] [--stop-bits 1|2]\n"
    "         [--format position-angles|position-matrix] [--range-in 36|72|144]\n"
    "         [--count N] [--timeout-s S] [--no-init] [--json]\n"
    "Prints 't_s x_m y_m z_m roll_rad pitch_rad yaw_rad' per record (or JSON with\n"
    "position_m and angles_rad in the Flock's Z, Y, X order), then the counters.\n"
    "Defaults: 38400 baud 8N2, position-angles, 36 in, count 0 (until the port\n"
    "closes, --timeout-s without a record, or Ctrl-C), timeout 5 s.\n";

constexpr std::array<OptionSpec, 10> kOptions{{{"--port", true},
                                               {"--baud", true},
                                               {"--stop-bits", true},
                                               {"--format", true},
                                               {"--range-in", true},
                                               {"--count", true},
                                               {"--timeout-s", true},
                                               {"--no-init", false},
                                               {"--json", false},
                                               {"--help", false}}};

int usage_error(const std::string& message) {
  std::fprintf(stderr, "handctl tracker-echo: %s\n%.*s", message.c_str(),
               static_cast<int>(kUsage.size()), kUsage.data());
  return kExitUsage;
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

}  // namespace

int tracker_echo(std::span<const std::string_view> arguments) {
  std::string error;
  const auto parsed = parse_arguments(arguments, kOptions, error);
  if (!parsed) {
    return usage_error(error);
  }
  if (parsed->has_flag("--help")) {
    std::fputs(std::string(kUsage).c_str(), stdout);
    return kExitOk;
  }
  if (!parsed->positionals.empty()) {
    return usage_error("unexpected argument '" + parsed->positionals.front() + "'");
  }
  const auto port_path = parsed->value("--port");
  if (!port_path) {
    return usage_error("option '--port' is required");
  }
  drivers::flock::TrackerConfig config;
  if (const auto baud = parsed->value("--baud")) {
    const auto value = parse_unsigned("--baud", *baud, error);
    if (!value) {
      return usage_error(error);
    }
    if (!drivers::is_supported_baud(static_cast<std::uint32_t>(*value))) {
      return usage_error("option '--baud': " + std::string(*baud) +
                         " is not one of 1200 2400 4800 9600 19200 38400 57600 115200");
    }
    config.serial.baud = static_cast<std::uint32_t>(*value);
  }
  if (const auto stop_bits = parsed->value("--stop-bits")) {
    if (*stop_bits != "1" && *stop_bits != "2") {
      return usage_error("option '--stop-bits': '" + std::string(*stop_bits) + "' is not 1 or 2");
    }
    config.serial.stop_bits = static_cast<std::uint8_t>(*stop_bits == "1" ? 1 : 2);
  }
  if (const auto format = parsed->value("--format")) {
    if (*format == "position-angles") {
      config.format = drivers::flock::RecordFormat::position_angles;
    } else if (*format == "position-matrix") {
      config.format = drivers::flock::RecordFormat::position_matrix;
    } else {
      return usage_error("option '--format': '" + std::string(*format) +
                         "' is not position-angles or position-matrix");
    }
  }
  if (const auto range = parsed->value("--range-in")) {
    const auto value = parse_double("--range-in", *range, error);
    if (!value || !drivers::flock::is_valid_range_in(*value)) {
      return usage_error("option '--range-in': '" + std::string(*range) + "' is not 36, 72 or 144");
    }
    config.conversion.range_in = *value;
  }
  std::uint64_t count = 0;
  if (const auto text = parsed->value("--count")) {
    const auto value = parse_unsigned("--count", *text, error);
    if (!value) {
      return usage_error(error);
    }
    count = *value;
  }
  double timeout_s = 5.0;
  if (const auto text = parsed->value("--timeout-s")) {
    const auto value = parse_double("--timeout-s", *text, error);
    if (!value || *value <= 0) {
      return usage_error(value ? "option '--timeout-s' must be positive" : error);
    }
    timeout_s = *value;
  }
  const bool json = parsed->has_flag("--json");
  const bool init = !parsed->has_flag("--no-init");

  drivers::TermiosSerialPort port;
  if (port.open(*port_path, error) != hal::Status::ok) {
    std::fprintf(stderr, "handctl tracker-echo: %s\n", error.c_str());
    return kExitFailure;
  }
  drivers::PosixClock clock;
  drivers::flock::FlockTracker tracker(port, clock, config);
  const std::string device(*port_path);
  const hal::Status started = init ? tracker.start([&device](std::string_view step,
                                                             hal::Status status) {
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
  })
                                   : tracker.start_listen_only();
  if (started != hal::Status::ok) {
    std::fprintf(stderr, "handctl tracker-echo: could not start the tracker on %s\n",
                 device.c_str());
    return kExitFailure;
  }

  std::signal(SIGINT, on_interrupt);
  std::signal(SIGTERM, on_interrupt);
  const hal::TimeNs start_ns = clock.now_ns();
  hal::TimeNs last_record_ns = start_ns;
  const auto timeout_ns = static_cast<hal::TimeNs>(timeout_s * 1e9);
  std::array<drivers::flock::TimedPose, 16> poses{};
  std::uint64_t printed = 0;
  int exit_code = kExitOk;
  while (g_interrupted == 0 && (count == 0 || printed < count)) {
    std::size_t got = 0;
    const hal::Status status = tracker.poll_all(poses, got);
    for (std::size_t i = 0; i < got && (count == 0 || printed < count); ++i) {
      print_pose(poses[i], start_ns, json);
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
      exit_code = kExitFailure;
      break;
    }
    if (got == 0) {
      if (clock.now_ns() - last_record_ns > timeout_ns) {
        std::fprintf(stderr, "handctl tracker-echo: no record for %.1f s on %s\n", timeout_s,
                     device.c_str());
        break;
      }
      (void)clock.sleep_until_ns(clock.now_ns() + 1'000'000);
    }
  }
  if (init) {
    (void)tracker.stop();
  }
  print_counters(tracker.counters(), json);
  if (count > 0 && printed < count) {
    std::fprintf(stderr, "handctl tracker-echo: %llu of %llu records\n",
                 static_cast<unsigned long long>(printed), static_cast<unsigned long long>(count));
    exit_code = kExitFailure;
  }
  return exit_code;
}

}  // namespace tools
