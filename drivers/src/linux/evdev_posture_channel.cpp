// evdev backend of the posture channels: EV_ABS events of the configured
// axes, non-blocking reads only.
#include "drivers/linux/evdev_posture_channel.hpp"

#include <fcntl.h>
#include <linux/input.h>
#include <sys/ioctl.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <limits>

#include "hal/errno_text.hpp"

namespace drivers {

static_assert(sizeof(input_event) <= 24, "partial buffer must hold one input_event");

EvdevPostureChannel::EvdevPostureChannel(const hal::Clock& clock,
                                         std::span<const EvdevAxis> axes) noexcept
    : clock_(clock), axis_count_(std::min(axes.size(), hal::kMaxPostureChannels)) {
  std::copy_n(axes.begin(), axis_count_, axes_.begin());
}

EvdevPostureChannel::~EvdevPostureChannel() {
  if (fd_ >= 0) {
    ::close(fd_);
  }
}

hal::Status EvdevPostureChannel::open(std::string_view device_path, std::string& error) {
  const std::string path(device_path);
  const int fd = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC);
  if (fd < 0) {
    error = "cannot open input device '" + path + "': " + hal::errno_text(errno);
    return hal::Status::io_error;
  }
  std::uint32_t known = 0;
  for (std::size_t channel = 0; channel < axis_count_; ++channel) {
    input_absinfo info{};
    if (::ioctl(fd, EVIOCGABS(axes_[channel].code), &info) != 0) {
      error = "input device '" + path + "' has no absolute axis " +
              std::to_string(axes_[channel].code) + " (channel " + std::to_string(channel) +
              "): " + hal::errno_text(errno);
      ::close(fd);
      return hal::Status::invalid_argument;
    }
    if (info.maximum <= info.minimum) {
      error = "input device '" + path + "' reports an empty range for axis " +
              std::to_string(axes_[channel].code) + " (channel " + std::to_string(channel) + ")";
      ::close(fd);
      return hal::Status::invalid_argument;
    }
    axes_[channel].minimum = info.minimum;
    axes_[channel].maximum = info.maximum;
    raw_[channel] = info.value;
    known |= 1U << channel;
  }
  adopt_fd(fd);
  known_mask_ = known;
  return hal::Status::ok;
}

void EvdevPostureChannel::adopt_fd(int fd) noexcept {
  if (fd_ >= 0) {
    ::close(fd_);
  }
  fd_ = fd;
  const int flags = ::fcntl(fd_, F_GETFL);
  if (flags >= 0) {
    (void)::fcntl(fd_, F_SETFL, flags | O_NONBLOCK);
  }
  partial_size_ = 0;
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
  if (fd_ < 0) {
    return hal::Status::closed;
  }
  constexpr std::size_t kEventSize = sizeof(input_event);
  // Bounded: a flooding device costs at most this many reads per cycle; the
  // rest waits in the kernel's buffer for the next cycle.
  constexpr int kMaxReadsPerPoll = 64;
  for (int reads = 0; reads < kMaxReadsPerPoll; ++reads) {
    const ssize_t got = ::read(fd_, partial_.data() + partial_size_, kEventSize - partial_size_);
    if (got < 0) {
      if (errno == EINTR) {
        continue;
      }
      if (errno == EAGAIN || errno == EWOULDBLOCK) {
        break;
      }
      return errno == ENODEV ? hal::Status::closed : hal::Status::io_error;
    }
    if (got == 0) {
      return hal::Status::closed;  // a pipe's writer gone; a real device never returns 0
    }
    partial_size_ += static_cast<std::size_t>(got);
    if (partial_size_ < kEventSize) {
      ++counters_.short_reads;
      continue;
    }
    partial_size_ = 0;
    input_event input{};
    std::memcpy(&input, partial_.data(), kEventSize);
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
