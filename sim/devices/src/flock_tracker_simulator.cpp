// Flock of Birds simulator: command handling and record emission.
#include "sim/flock_tracker_simulator.hpp"

#include <algorithm>
#include <cmath>

#include "sim/uart_misread.hpp"

namespace sim {

namespace {

// A record read at the wrong baud rate may come out longer than it went in.
constexpr std::size_t kMaxWrittenBytes = 8 * kMaxFlockRecordBytes;

constexpr std::uint8_t kPoint = 'B';
constexpr std::uint8_t kStream = '@';
constexpr std::uint8_t kRun = 'F';
constexpr std::uint8_t kSleep = 'G';
constexpr std::uint8_t kHemisphere = 'L';
constexpr std::uint8_t kExamineValue = 'O';
constexpr std::uint8_t kChangeValue = 'P';
constexpr std::uint8_t kPositionAngles = 'Y';
constexpr std::uint8_t kPositionMatrix = 'Z';
constexpr std::uint8_t kFirstFbbAddress = 0xF0;

constexpr std::uint8_t kParameterStatus = 0;
constexpr std::uint8_t kParameterPositionScaling = 3;
constexpr std::uint8_t kParameterMeasurementRate = 7;
constexpr std::uint8_t kParameterGroupMode = 35;
constexpr std::uint8_t kParameterAutoConfig = 50;

constexpr std::size_t kMaxRecordsPerStep = 16;

hal::TimeNs period_from_rate(double rate_hz) noexcept {
  return static_cast<hal::TimeNs>(std::llround(1e9 / std::max(rate_hz, 1.0)));
}

// Data bytes CHANGE VALUE takes after the parameter number (0: unknown).
std::size_t change_value_data_bytes(std::uint8_t parameter) noexcept {
  switch (parameter) {
    case kParameterPositionScaling:
    case kParameterMeasurementRate:
      return 2;
    case kParameterGroupMode:
    case kParameterAutoConfig:
      return 1;
    default:
      return 0;
  }
}

}  // namespace

FlockTrackerSimulator::FlockTrackerSimulator(hal::SerialPort& port,
                                             const WristTrajectory& trajectory,
                                             const FlockTrackerConfig& config) noexcept
    : port_(port),
      trajectory_(trajectory),
      config_(config),
      format_(config.format),
      position_scaling_(config.position_scaling),
      streaming_(config.streaming_at_power_up),
      record_period_ns_(period_from_rate(config.record_rate_hz)),
      random_(config.seed),
      imperfection_random_(config.seed ^ 0x9E3779B97F4A7C15ull) {
  // A uniformly random direction: a normalised Gaussian vector.
  double norm = 0.0;
  for (double& component : drift_direction_) {
    component = unit_normal_(imperfection_random_);
    norm += component * component;
  }
  norm = std::sqrt(norm);
  for (double& component : drift_direction_) {
    component = norm > 0.0 ? component / norm : 0.0;
  }
  unit_normal_.reset();
}

double FlockTrackerSimulator::range_in() const noexcept {
  if (config_.extended_range_transmitter) {
    return 144.0;
  }
  return position_scaling_ == 1 ? 72.0 : 36.0;
}

namespace {

template <typename Windows>
bool inside(const Windows& windows, hal::TimeNs now_ns) noexcept {
  return std::any_of(windows.begin(), windows.end(), [now_ns](const TrackerWindow& w) {
    return now_ns >= w.start_ns && now_ns < w.end_ns;
  });
}

}  // namespace

bool FlockTrackerSimulator::silenced(hal::TimeNs now_ns) const noexcept {
  return inside(config_.silences, now_ns);
}

bool FlockTrackerSimulator::dropped_out(hal::TimeNs now_ns) noexcept {
  if (config_.dropout_rate_hz <= 0.0) {
    return false;
  }
  if (now_ns < dropout_end_ns_) {
    return true;
  }
  // A dropout starts with this record at dropout_rate_hz on average.
  const double start_probability =
      config_.dropout_rate_hz * static_cast<double>(record_period_ns_) * 1e-9;
  if (unit_uniform_(imperfection_random_) >= start_probability) {
    return false;
  }
  const double length_s = config_.max_dropout_s * (1.0 - unit_uniform_(imperfection_random_));
  dropout_end_ns_ = now_ns + static_cast<hal::TimeNs>(length_s * 1e9);
  return true;
}

void FlockTrackerSimulator::add_drift(hal::TimeNs sample_time_ns, TrackerPose& pose) noexcept {
  if (config_.drift_m_per_s <= 0.0) {
    return;
  }
  if (!drift_start_ns_) {
    drift_start_ns_ = sample_time_ns;
  }
  const double drift_m =
      config_.drift_m_per_s * static_cast<double>(sample_time_ns - *drift_start_ns_) * 1e-9;
  for (std::size_t axis = 0; axis < 3; ++axis) {
    pose.position_m[axis] += drift_m * drift_direction_[axis];
  }
}

void FlockTrackerSimulator::write_garbage() noexcept {
  std::uint8_t noise[kMaxFlockRecordBytes];
  const std::size_t size = std::min(config_.garbage_bytes_per_record, sizeof noise);
  for (std::size_t i = 0; i < size; ++i) {
    noise[i] = static_cast<std::uint8_t>(random_() & 0xFFu);
  }
  counters_.garbage_bytes += size;
  write_bytes(noise, size, false);
}

void FlockTrackerSimulator::step(hal::TimeNs now_ns) noexcept {
  if (!started_) {
    started_ = true;
    next_record_ns_ = now_ns;
  }
  if (rts_source_ != nullptr) {
    hold_in_reset(rts_source_->peer_rts(), now_ns);
  }
  if (in_reset_ || now_ns < booted_at_ns_) {
    discard_input();
    return;
  }
  std::uint8_t buffer[64];
  std::size_t bytes_read = 0;
  while (port_.read(buffer, bytes_read) == hal::Status::ok && bytes_read > 0) {
    for (std::size_t i = 0; i < bytes_read; ++i) {
      handle_byte(buffer[i], now_ns);
    }
  }
  if (!streaming_) {
    return;
  }
  std::size_t emitted = 0;
  while (next_record_ns_ <= now_ns) {
    if (emitted < kMaxRecordsPerStep) {
      emit_record(next_record_ns_, next_record_ns_);
      ++emitted;
    } else {
      ++counters_.records_skipped;
    }
    next_record_ns_ += record_period_ns_;
  }
}

void FlockTrackerSimulator::hold_in_reset(bool asserted, hal::TimeNs now_ns) noexcept {
  if (asserted && !in_reset_) {
    ++counters_.resets;
    streaming_ = false;
    format_ = config_.format;
    position_scaling_ = config_.position_scaling;
    record_period_ns_ = period_from_rate(config_.record_rate_hz);
    pending_needed_ = 0;
    pending_args_.clear();
  } else if (!asserted && in_reset_) {
    booted_at_ns_ = now_ns + config_.reset_boot_ns;
  }
  in_reset_ = asserted;
}

void FlockTrackerSimulator::discard_input() noexcept {
  std::uint8_t buffer[64];
  std::size_t bytes_read = 0;
  while (port_.read(buffer, bytes_read) == hal::Status::ok && bytes_read > 0) {
  }
}

void FlockTrackerSimulator::handle_byte(std::uint8_t byte, hal::TimeNs now_ns) noexcept {
  if (pending_needed_ > 0) {
    pending_args_.push_back(byte);
    if (pending_args_.size() < pending_needed_) {
      return;
    }
    pending_needed_ = 0;
    if (pending_command_ == kChangeValue) {
      if (pending_args_.size() == 1) {
        // Only the parameter so far: now we know how many data bytes follow.
        pending_needed_ = 1 + change_value_data_bytes(pending_args_[0]);
        if (pending_needed_ > 1) {
          return;
        }
        pending_needed_ = 0;
      }
      handle_change_value(now_ns);
    } else if (pending_command_ == kExamineValue) {
      handle_examine_value(pending_args_[0]);
    }
    pending_args_.clear();
    return;
  }
  ++counters_.commands;
  switch (byte) {
    case kStream:
      streaming_ = true;
      next_record_ns_ = now_ns;
      return;
    case kPoint:
      streaming_ = false;  // any command but STREAM ends stream mode
      emit_record(now_ns, now_ns);
      return;
    case kSleep:
      streaming_ = false;
      return;
    case kRun:
      return;
    case kPositionAngles:
      format_ = FlockRecordFormat::position_angles;
      return;
    case kPositionMatrix:
      format_ = FlockRecordFormat::position_matrix;
      return;
    case kChangeValue:
    case kExamineValue:
      pending_command_ = byte;
      pending_needed_ = 1;
      pending_args_.clear();
      return;
    case kHemisphere:
      pending_command_ = byte;
      pending_needed_ = 2;
      pending_args_.clear();
      return;
    default:
      if (byte >= kFirstFbbAddress) {
        return;  // RS232-TO-FBB: one bird here, the prefix changes nothing
      }
      --counters_.commands;
      ++counters_.unknown_command_bytes;
      return;
  }
}

void FlockTrackerSimulator::handle_change_value(hal::TimeNs) noexcept {
  const std::uint8_t parameter = pending_args_[0];
  if (pending_args_.size() < 3) {
    if (change_value_data_bytes(parameter) == 0) {
      ++counters_.unknown_command_bytes;
    }
    return;
  }
  const auto word = static_cast<std::uint16_t>(pending_args_[1] | (pending_args_[2] << 8));
  if (parameter == kParameterPositionScaling) {
    position_scaling_ = word;
  } else if (parameter == kParameterMeasurementRate) {
    // The word is Hz × 256.
    record_period_ns_ = period_from_rate(word / 256.0);
  }
}

void FlockTrackerSimulator::handle_examine_value(std::uint8_t parameter) noexcept {
  std::uint16_t word = 0;
  switch (parameter) {
    case kParameterStatus:
      word = 0;
      break;
    case kParameterPositionScaling:
      word = position_scaling_;
      break;
    case kParameterMeasurementRate:
      word = static_cast<std::uint16_t>(
          std::lround(1e9 / static_cast<double>(record_period_ns_) * 256.0));
      break;
    default:
      ++counters_.unknown_command_bytes;
      return;
  }
  // Parameter answers are plain little-endian words, not 7-bit record words.
  const std::uint8_t reply[2] = {static_cast<std::uint8_t>(word & 0xFFu),
                                 static_cast<std::uint8_t>(word >> 8)};
  write_bytes(reply, sizeof reply, false);
}

void FlockTrackerSimulator::emit_record(hal::TimeNs sample_time_ns, hal::TimeNs now_ns) noexcept {
  if (silenced(now_ns)) {
    ++counters_.records_silenced;
    return;
  }
  if (dropped_out(now_ns)) {
    ++counters_.records_dropped_out;
    return;
  }
  TrackerPose pose = trajectory_.sensor_pose_at(sample_time_ns - config_.latency_ns);
  add_drift(sample_time_ns, pose);
  if (config_.position_noise_m > 0.0) {
    for (double& coordinate : pose.position_m) {
      coordinate += config_.position_noise_m * unit_normal_(random_);
    }
  }
  if (config_.angle_noise_rad > 0.0) {
    std::array<double, 3> angles = zyx_angles_from_rotation(pose.rotation);
    for (double& angle : angles) {
      angle += config_.angle_noise_rad * unit_normal_(random_);
    }
    pose.rotation = rotation_from_zyx_angles(angles);
  }
  if (inside(config_.garbage, now_ns)) {
    write_garbage();
  }
  std::uint8_t record[kMaxFlockRecordBytes];
  const std::size_t size = encode_flock_record(format_, pose, range_in(), record);
  if (inside(config_.wrong_baud, now_ns)) {
    std::uint8_t misread[kMaxWrittenBytes];
    const std::size_t misread_size =
        uart_misread({record, size}, config_.wrong_baud_ratio, misread);
    ++counters_.misread_records;
    write_bytes(misread, misread_size, true);
    ++counters_.records_sent;
    return;
  }
  write_bytes(record, size, true);
  ++counters_.records_sent;
}

void FlockTrackerSimulator::write_bytes(const std::uint8_t* bytes, std::size_t size,
                                        bool may_drop) noexcept {
  std::uint8_t kept[kMaxWrittenBytes];
  std::size_t kept_size = 0;
  for (std::size_t i = 0; i < size && kept_size < sizeof kept; ++i) {
    if (may_drop && config_.byte_drop_probability > 0.0 &&
        unit_uniform_(random_) < config_.byte_drop_probability) {
      ++counters_.bytes_dropped;
      continue;
    }
    kept[kept_size++] = bytes[i];
  }
  std::size_t written = 0;
  if (kept_size > 0) {
    port_.write(std::span<const std::uint8_t>(kept, kept_size), written);
  }
  counters_.bytes_sent += written;
  counters_.bytes_refused += kept_size - written;
}

}  // namespace sim
