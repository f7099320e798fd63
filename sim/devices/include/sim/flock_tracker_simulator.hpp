// Simulated Ascension Flock of Birds on the device end of any hal::SerialPort
// (an in-process SerialPipe for lockstep, a pseudo-terminal for real time).
// It follows a wrist trajectory and answers the commands the driver needs:
// STREAM '@', POINT 'B', record formats 'Y' (POSITION/ANGLES) and 'Z'
// (POSITION/MATRIX), CHANGE VALUE 'P' and EXAMINE VALUE 'O' of position
// scaling (3) and measurement rate (7), RUN 'F' / SLEEP 'G', HEMISPHERE 'L'
// and the RS232-TO-FBB prefix. Optional Gaussian noise, latency, dropped
// bytes and silences, all deterministic from the seed.
#pragma once

#include <array>
#include <boost/container/static_vector.hpp>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <random>

#include "hal/clock.hpp"
#include "hal/serial_port.hpp"
#include "sim/flock_record_encoder.hpp"
#include "sim/serial_pipe.hpp"
#include "sim/stepped_device.hpp"

namespace sim {

// The sensor pose in the tracker frame at a time: the scripted user or the
// physics implements it. Called on the stepping thread; must not allocate.
class WristTrajectory {
 public:
  virtual ~WristTrajectory() = default;
  virtual TrackerPose sensor_pose_at(hal::TimeNs time_ns) const noexcept = 0;
};

struct TrackerWindow {
  hal::TimeNs start_ns = 0;
  hal::TimeNs end_ns = 0;  // exclusive
};

struct FlockTrackerConfig {
  FlockRecordFormat format = FlockRecordFormat::position_angles;  // the Flock's power-up format
  bool extended_range_transmitter = false;  // 144-inch range, whatever the scaling says
  std::uint16_t position_scaling = 0;       // parameter 3: 0 = 36 in, 1 = 72 in
  double record_rate_hz = 100.0;            // stream mode
  bool streaming_at_power_up = false;       // a unit already streaming (tracker-echo --no-init)
  hal::TimeNs latency_ns = 0;               // records show the pose this long ago
  double position_noise_m = 0.0;            // standard deviation per axis
  double angle_noise_rad = 0.0;             // standard deviation per Z/Y/X angle
  double byte_drop_probability = 0.0;
  // A slow drift of the measured position: drift_m_per_s along one random
  // direction (drawn from the seed), from the first record on.
  double drift_m_per_s = 0.0;
  // Random dropouts: whole records missing, dropouts starting at
  // dropout_rate_hz on average, each of a length uniform in (0, max_dropout_s].
  double dropout_rate_hz = 0.0;
  double max_dropout_s = 0.2;
  std::uint64_t seed = 1;
  boost::container::static_vector<TrackerWindow, 8> silences;  // no bytes at all in these
  // Random bytes (a noisy line) before each record in these windows.
  boost::container::static_vector<TrackerWindow, 8> garbage;
  std::size_t garbage_bytes_per_record = 8;
  // In these windows the host's UART runs at wrong_baud_ratio times the
  // unit's baud rate: the host reads what uart_misread() makes of the bytes.
  boost::container::static_vector<TrackerWindow, 8> wrong_baud;
  double wrong_baud_ratio = 1.0;
  // After RTS drops (end of a reset) the unit ignores input this long.
  hal::TimeNs reset_boot_ns = 1'000'000'000;
};

struct FlockTrackerCounters {
  std::uint64_t records_sent = 0;
  std::uint64_t records_silenced = 0;
  std::uint64_t records_dropped_out = 0;  // random dropouts (dropout_rate_hz)
  std::uint64_t bytes_sent = 0;
  std::uint64_t bytes_dropped = 0;    // dropped on purpose (fault injection)
  std::uint64_t garbage_bytes = 0;    // random bytes sent on purpose
  std::uint64_t misread_records = 0;  // records sent through the wrong-baud model
  std::uint64_t bytes_refused = 0;    // the port had no room
  std::uint64_t commands = 0;
  std::uint64_t unknown_command_bytes = 0;
  std::uint64_t records_skipped = 0;  // more records due in one step than it emits
  std::uint64_t resets = 0;
};

class FlockTrackerSimulator final : public SteppedDevice {
 public:
  FlockTrackerSimulator(hal::SerialPort& port, const WristTrajectory& trajectory,
                        const FlockTrackerConfig& config) noexcept;

  // Reads and obeys pending commands, then writes the records due by now.
  // \note allocation-free; call from one thread
  void step(hal::TimeNs now_ns) noexcept override;

  // RTS resets the unit (devices.md §D): while it is held high the tracker is
  // silent and forgets its settings; after it drops, the unit boots for
  // reset_boot_ns. Either call hold_in_reset() from the runner, or let the
  // tracker follow the RTS line the host drives on a SerialPipe.
  void hold_in_reset(bool asserted, hal::TimeNs now_ns) noexcept;
  void follow_rts_of(const SerialPipeEnd& device_end) noexcept { rts_source_ = &device_end; }

  bool streaming() const noexcept { return streaming_; }
  FlockRecordFormat format() const noexcept { return format_; }
  double range_in() const noexcept;
  // Period of stream mode, and the time of the next streamed record.
  hal::TimeNs record_period_ns() const noexcept { return record_period_ns_; }
  hal::TimeNs next_record_ns() const noexcept { return next_record_ns_; }
  const FlockTrackerCounters& counters() const noexcept { return counters_; }

 private:
  void handle_byte(std::uint8_t byte, hal::TimeNs now_ns) noexcept;
  void handle_change_value(hal::TimeNs now_ns) noexcept;
  void handle_examine_value(std::uint8_t parameter) noexcept;
  void emit_record(hal::TimeNs sample_time_ns, hal::TimeNs now_ns) noexcept;
  void write_bytes(const std::uint8_t* bytes, std::size_t size, bool may_drop) noexcept;
  bool silenced(hal::TimeNs now_ns) const noexcept;
  bool dropped_out(hal::TimeNs now_ns) noexcept;
  void add_drift(hal::TimeNs sample_time_ns, TrackerPose& pose) noexcept;
  void write_garbage() noexcept;

  void discard_input() noexcept;

  hal::SerialPort& port_;
  const SerialPipeEnd* rts_source_ = nullptr;
  bool in_reset_ = false;
  hal::TimeNs booted_at_ns_ = 0;
  const WristTrajectory& trajectory_;
  FlockTrackerConfig config_;
  FlockRecordFormat format_;
  std::uint16_t position_scaling_;
  bool streaming_;
  bool started_ = false;
  hal::TimeNs record_period_ns_;
  hal::TimeNs next_record_ns_ = 0;
  // Multi-byte command being collected: the command byte, then its arguments.
  std::uint8_t pending_command_ = 0;
  std::size_t pending_needed_ = 0;
  boost::container::static_vector<std::uint8_t, 4> pending_args_;
  std::mt19937_64 random_;
  std::normal_distribution<double> unit_normal_{0.0, 1.0};
  std::uniform_real_distribution<double> unit_uniform_{0.0, 1.0};
  // The input imperfections draw from their own generator, so turning one on
  // leaves every other random sequence of a scenario as it was.
  std::mt19937_64 imperfection_random_;
  std::array<double, 3> drift_direction_{};
  std::optional<hal::TimeNs> drift_start_ns_;
  hal::TimeNs dropout_end_ns_ = 0;
  FlockTrackerCounters counters_;
};

}  // namespace sim
