// The Flock of Birds driver over any hal::SerialPort: start-up (configuration
// time, through hal::Clock) and a non-blocking poll for the RT loop.
#pragma once

#include <array>
#include <cstdint>
#include <functional>
#include <optional>
#include <span>
#include <string_view>

#include "drivers/flock/pose_conversion.hpp"
#include "drivers/flock/record_parser.hpp"
#include "hal/clock.hpp"
#include "hal/serial_port.hpp"
#include "hal/wrist_sample.hpp"

namespace drivers::flock {

struct TrackerConfig {
  hal::SerialConfig serial{38400, 8, hal::Parity::none, 2};  // Flatland's 8N2
  RecordFormat format = RecordFormat::position_angles;
  ConversionConfig conversion{};
  bool group_mode = false;
  bool reset_with_rts = true;  // RTS high 1 s, low, wait 2 s
  double reset_high_s = 1.0;
  double reset_settle_s = 2.0;
  std::uint8_t auto_configure_birds = 0;  // 0: standalone bird, no auto-configure
  double auto_configure_pause_s = 0.3;
  bool stream = true;  // '@'; false: point mode, one 'B' per request_point()
  std::size_t max_bytes_per_poll = 256;
};

struct TimedPose {
  TrackerPose pose{};
  hal::TimeNs time_ns = 0;  // when the record's last byte was read
};

struct TrackerCounters {
  ParserCounters parser{};
  std::uint64_t read_errors = 0;
  std::uint64_t write_errors = 0;
};

using TrackerProgressCallback = std::function<void(std::string_view step, hal::Status status)>;

class FlockTracker {
 public:
  FlockTracker(hal::SerialPort& port, hal::Clock& clock, const TrackerConfig& config) noexcept;

  // Configures the port, resets through RTS (not_supported is reported and
  // skipped), auto-configures, sets scaling and record format, starts the
  // stream. Configuration time; takes about 3 s with the reset.
  hal::Status start(const TrackerProgressCallback& progress = {});

  // Configures the port only and parses whatever arrives (--no-init).
  hal::Status start_listen_only();

  // Point mode: asks for one record.
  // \note real-time safe
  hal::Status request_point() noexcept;

  // Drains up to max_bytes_per_poll bytes. Returns ok with the newest sample
  // when at least one record completed, would_block when none did.
  // \note real-time safe
  hal::Status poll(hal::WristSample& latest, TrackerPose* latest_pose = nullptr) noexcept;

  // Every record completed since the last call, oldest first, up to
  // out.size(); bytes of later records stay in the port for the next call
  // (reads are at most one record long, so a read completes at most one).
  // \note real-time safe
  hal::Status poll_all(std::span<TimedPose> out, std::size_t& count) noexcept;

  // Stops streaming ('B' ends stream mode).
  hal::Status stop() noexcept;

  TrackerCounters counters() const noexcept;

 private:
  hal::Status write_all(std::span<const std::uint8_t> bytes) noexcept;
  void sleep_s(double seconds) noexcept;

  hal::SerialPort& port_;
  hal::Clock& clock_;
  TrackerConfig config_;
  RecordParser parser_;
  TrackerCounters counters_{};
};

}  // namespace drivers::flock
