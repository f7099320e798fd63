// Flock start-up order from devices.md §D: RTS reset, auto-configure with
// pauses, scaling, record format, then stream.
#include "drivers/flock/flock_tracker.hpp"

#include <cmath>

#include "drivers/flock/commands.hpp"

namespace drivers::flock {

FlockTracker::FlockTracker(hal::SerialPort& port, hal::Clock& clock,
                           const TrackerConfig& config) noexcept
    : port_(port),
      clock_(clock),
      config_(config),
      parser_(ParserConfig{config.format, config.group_mode}) {}

void FlockTracker::sleep_s(double seconds) noexcept {
  (void)clock_.sleep_until_ns(clock_.now_ns() +
                              static_cast<hal::TimeNs>(std::llround(seconds * 1e9)));
}

hal::Status FlockTracker::write_all(std::span<const std::uint8_t> bytes) noexcept {
  std::size_t written_total = 0;
  // Commands are a few bytes; a full output buffer is retried a bounded number of times.
  for (int attempt = 0; attempt < 100 && written_total < bytes.size(); ++attempt) {
    std::size_t written = 0;
    const hal::Status status = port_.write(bytes.subspan(written_total), written);
    written_total += written;
    if (status != hal::Status::ok && status != hal::Status::would_block) {
      ++counters_.write_errors;
      return status;
    }
    if (written_total < bytes.size()) {
      sleep_s(0.001);
    }
  }
  if (written_total < bytes.size()) {
    ++counters_.write_errors;
    return hal::Status::timeout;
  }
  return hal::Status::ok;
}

hal::Status FlockTracker::start_listen_only() {
  parser_.reset();
  return port_.configure(config_.serial);
}

hal::Status FlockTracker::start(const TrackerProgressCallback& progress) {
  const auto report = [&progress](std::string_view step, hal::Status status) {
    if (progress) {
      progress(step, status);
    }
  };
  if (!is_valid_range_in(config_.conversion.range_in)) {
    report("range", hal::Status::invalid_argument);
    return hal::Status::invalid_argument;
  }
  hal::Status status = port_.configure(config_.serial);
  report("configure serial port", status);
  if (status != hal::Status::ok) {
    return status;
  }
  if (config_.reset_with_rts) {
    status = port_.set_modem_lines(true, false);
    report("reset: RTS high", status);
    if (status == hal::Status::ok) {
      sleep_s(config_.reset_high_s);
      status = port_.set_modem_lines(false, false);
      report("reset: RTS low", status);
      sleep_s(config_.reset_settle_s);
    } else if (status != hal::Status::not_supported) {
      return status;
    }
  }
  (void)port_.flush();
  if (config_.auto_configure_birds > 0) {
    sleep_s(config_.auto_configure_pause_s);
    status = write_all(encode_auto_configure(config_.auto_configure_birds).view());
    report("auto-configure", status);
    if (status != hal::Status::ok) {
      return status;
    }
    sleep_s(config_.auto_configure_pause_s);
  }
  if (config_.conversion.range_in != 144.0) {
    status = write_all(encode_position_scaling(config_.conversion.range_in == 72.0).view());
    report("position scaling", status);
    if (status != hal::Status::ok) {
      return status;
    }
  }
  status = write_all(encode_single(format_command(config_.format)).view());
  report("record format", status);
  if (status != hal::Status::ok) {
    return status;
  }
  parser_.reset();
  if (config_.stream) {
    status = write_all(encode_single(kCommandStream).view());
    report("stream", status);
  }
  return status;
}

hal::Status FlockTracker::request_point() noexcept {
  std::size_t written = 0;
  const std::uint8_t command = kCommandPoint;
  const hal::Status status = port_.write(std::span<const std::uint8_t>(&command, 1), written);
  if (status != hal::Status::ok || written != 1) {
    ++counters_.write_errors;
    return status == hal::Status::ok ? hal::Status::would_block : status;
  }
  return hal::Status::ok;
}

hal::Status FlockTracker::poll(hal::WristSample& latest, TrackerPose* latest_pose) noexcept {
  std::array<std::uint8_t, 64> chunk{};
  std::size_t taken = 0;
  bool got_record = false;
  hal::TimeNs newest_ns = 0;
  while (taken < config_.max_bytes_per_poll) {
    std::size_t bytes_read = 0;
    const hal::Status status = port_.read(chunk, bytes_read);
    if (status == hal::Status::would_block || (status == hal::Status::ok && bytes_read == 0)) {
      break;
    }
    if (status != hal::Status::ok) {
      ++counters_.read_errors;
      if (!got_record) {
        return status;
      }
      break;
    }
    taken += bytes_read;
    for (std::size_t i = 0; i < bytes_read; ++i) {
      if (parser_.push(chunk[i])) {
        newest_ns = clock_.now_ns();
        got_record = true;
      }
    }
  }
  if (!got_record) {
    return hal::Status::would_block;
  }
  // Only the newest record is returned, so only it is converted.
  const TrackerPose pose = to_pose(parser_.record(), config_.conversion);
  latest = to_wrist_sample(pose, newest_ns);
  if (latest_pose != nullptr) {
    *latest_pose = pose;
  }
  return hal::Status::ok;
}

hal::Status FlockTracker::poll_all(std::span<TimedPose> out, std::size_t& count) noexcept {
  count = 0;
  std::array<std::uint8_t, 25> chunk{};
  const std::size_t chunk_size = parser_.record_size_bytes();
  std::size_t taken = 0;
  while (count < out.size() && taken < config_.max_bytes_per_poll) {
    std::size_t bytes_read = 0;
    const hal::Status status =
        port_.read(std::span<std::uint8_t>(chunk.data(), chunk_size), bytes_read);
    if (status == hal::Status::would_block || (status == hal::Status::ok && bytes_read == 0)) {
      break;
    }
    if (status != hal::Status::ok) {
      ++counters_.read_errors;
      return count > 0 ? hal::Status::ok : status;
    }
    taken += bytes_read;
    for (std::size_t i = 0; i < bytes_read; ++i) {
      if (parser_.push(chunk[i])) {
        out[count++] = TimedPose{to_pose(parser_.record(), config_.conversion), clock_.now_ns()};
      }
    }
  }
  return count > 0 ? hal::Status::ok : hal::Status::would_block;
}

hal::Status FlockTracker::stop() noexcept {
  return write_all(encode_single(kCommandPoint).view());
}

TrackerCounters FlockTracker::counters() const noexcept {
  TrackerCounters counters = counters_;
  counters.parser = parser_.counters();
  return counters;
}

}  // namespace drivers::flock
