// evdev backend of the posture channels: EV_ABS events of the configured
// axes, non-blocking reads only.
#include "drivers/linux/evdev_posture_channel.hpp"

#include <linux/input.h>
#include <sys/ioctl.h>

#include <algorithm>
#include <cerrno>
#include <limits>

#include "hal/errno_text.hpp"

namespace drivers {

EvdevPostureChannel::EvdevPostureChannel(const hal::Clock& clock,
                                         std::span<const EvdevAxis> axes) noexcept
    : clock_(clock), axis_count_(std::min(axes.size(), hal::kMaxPostureChannels)) {
  std::copy_n(axes.begin(), axis_count_, axes_.begin());
}

hal::Status EvdevPostureChannel::open(std::string_view device_path, std::string& error) {
  if (const hal::Status opened = reader_.open(device_path, error); opened != hal::Status::ok) {
    return opened;
  }
  const std::string path(device_path);
  known_mask_ = 0;
  for (std::size_t channel = 0; channel < axis_count_; ++channel) {
    input_absinfo info{};
    if (::ioctl(reader_.fd(), EVIOCGABS(axes_[channel].code), &info) != 0) {
      error = "input device '" + path + "' has no absolute axis " +
              std::to_string(axes_[channel].code) + " (channel " + std::to_string(channel) +
              "): " + hal::errno_text(errno);
      reader_.close();
      return hal::Status::invalid_argument;
    }
    if (info.maximum <= info.minimum) {
      error = "input device '" + path + "' reports an empty range for axis " +
              std::to_string(axes_[channel].code) + " (channel " + std::to_string(channel) + ")";
      reader_.close();
      return hal::Status::invalid_argument;
    }
    axes_[channel].minimum = info.minimum;
    axes_[channel].maximum = info.maximum;
    raw_[channel] = info.value;
    known_mask_ |= 1U << channel;
  }
  return hal::Status::ok;
}

void EvdevPostureChannel::adopt_fd(int fd) noexcept {
  reader_.adopt_fd(fd);
  known_mask_ = 0;
}

void EvdevPostureChannel::apply(std::uint16_t code, std::int32_t value) noexcept {
  for (std::size_t channel = 0; channel < axis_count_; ++channel) {
    if (axes_[channel].code == code) {
      raw_[channel] = value;
      known_mask_ |= 1U << channel;
      ++counters_.axis_events;
      return;
    }
  }
  ++counters_.other_events;
}

hal::Status EvdevPostureChannel::poll(hal::PostureChannelReading& reading) noexcept {
  // Bounded: a flooding device costs at most this many records per cycle;
  // the rest waits in the kernel's buffer for the next cycle.
  constexpr int kMaxRecordsPerPoll = 64;
  for (int records = 0; records < kMaxRecordsPerPoll; ++records) {
    input_event input{};
    const hal::Status status = reader_.next(input);
    if (status == hal::Status::would_block) {
      break;
    }
    if (status != hal::Status::ok) {
      return status;  // gone: the controller's staleness timer takes it from here
    }
    if (input.type == EV_ABS) {
      apply(input.code, input.value);
    } else {
      ++counters_.other_events;
    }
  }
  if (known_mask_ == 0) {
    return hal::Status::would_block;
  }
  for (std::size_t channel = 0; channel < axis_count_; ++channel) {
    const EvdevAxis& axis = axes_[channel];
    const double span = static_cast<double>(axis.maximum) - static_cast<double>(axis.minimum);
    reading.values[channel] =
        span > 0.0 ? (static_cast<double>(raw_[channel]) - axis.minimum) / span
                   : std::numeric_limits<double>::quiet_NaN();  // no range: counted as bad
  }
  reading.fresh_mask = known_mask_;
  reading.time_ns = clock_.now_ns();
  return hal::Status::ok;
}

}  // namespace drivers
