// SocketCAN backend. Set-up follows devices.md §C: socket, SIOCGIFINDEX,
// bind; error frames through CAN_RAW_ERR_FILTER.
#include "drivers/linux/socketcan_bus.hpp"

#include <fcntl.h>
#include <linux/can.h>
#include <linux/can/error.h>
#include <linux/can/raw.h>
#include <net/if.h>
#include <poll.h>
#include <sys/ioctl.h>
#include <sys/socket.h>
#include <unistd.h>

#include <array>
#include <cerrno>
#include <cstring>

#include "drivers/linux/socketcan_error_frames.hpp"
#include "hal/errno_text.hpp"

namespace drivers {
namespace {}  // namespace

SocketCanBus::SocketCanBus(const hal::Clock& clock) noexcept : clock_(clock) {}

SocketCanBus::~SocketCanBus() {
  close();
}

void SocketCanBus::close() noexcept {
  if (fd_ >= 0) {
    ::close(fd_);
    fd_ = -1;
  }
}

hal::Status SocketCanBus::open(std::string_view interface_name, std::string& error) {
  close();
  const std::string name(interface_name);
  if (name.empty() || name.size() >= IFNAMSIZ) {
    error = "CAN interface name '" + name + "' is empty or longer than " +
            std::to_string(IFNAMSIZ - 1) + " characters";
    return hal::Status::invalid_argument;
  }
  const int fd = ::socket(PF_CAN, SOCK_RAW | SOCK_NONBLOCK | SOCK_CLOEXEC, CAN_RAW);
  if (fd < 0) {
    const int socket_errno = errno;
    error = "socket(PF_CAN, SOCK_RAW, CAN_RAW) failed: " + hal::errno_text(socket_errno);
    if (socket_errno == EAFNOSUPPORT || socket_errno == EPROTONOSUPPORT) {
      error +=
          " (this kernel has no SocketCAN support: load can and can_raw, or use "
          "another CanBus backend)";
    }
    return hal::Status::not_supported;
  }
  ifreq request{};
  std::memcpy(request.ifr_name, name.c_str(), name.size() + 1);
  if (::ioctl(fd, SIOCGIFINDEX, &request) < 0) {
    error = "CAN interface '" + name + "' does not exist (" + hal::errno_text(errno) +
            "); for a virtual bus: ip link add dev " + name + " type vcan";
    ::close(fd);
    return hal::Status::closed;
  }
  const int index = request.ifr_ifindex;
  if (::ioctl(fd, SIOCGIFFLAGS, &request) == 0 && (request.ifr_flags & IFF_UP) == 0) {
    error = "CAN interface '" + name + "' is down: ip link set up " + name;
    ::close(fd);
    return hal::Status::closed;
  }
  const can_err_mask_t error_mask = CAN_ERR_MASK;
  if (::setsockopt(fd, SOL_CAN_RAW, CAN_RAW_ERR_FILTER, &error_mask, sizeof(error_mask)) < 0) {
    error = "CAN interface '" + name + "': enabling error frames failed: " + hal::errno_text(errno);
    ::close(fd);
    return hal::Status::io_error;
  }
  sockaddr_can address{};
  address.can_family = AF_CAN;
  address.can_ifindex = index;
  if (::bind(fd, reinterpret_cast<sockaddr*>(&address), sizeof(address)) < 0) {
    error = "CAN interface '" + name + "': bind failed: " + hal::errno_text(errno);
    ::close(fd);
    return hal::Status::io_error;
  }
  fd_ = fd;
  state_ = hal::CanBusState::error_active;
  return hal::Status::ok;
}

hal::Status SocketCanBus::send(const hal::CanFrame& frame, hal::TimeNs deadline_ns) noexcept {
  if (fd_ < 0) {
    return hal::Status::closed;
  }
  if (frame.dlc > 8 || (!frame.extended && frame.id > CAN_SFF_MASK) ||
      (frame.extended && frame.id > CAN_EFF_MASK)) {
    ++counters_.tx_dropped;
    return hal::Status::invalid_argument;
  }
  if (state_ == hal::CanBusState::bus_off) {
    ++counters_.tx_dropped;
    return hal::Status::bus_off;
  }
  can_frame raw{};
  raw.can_id = frame.id | (frame.extended ? CAN_EFF_FLAG : 0U) | (frame.remote ? CAN_RTR_FLAG : 0U);
  raw.len = frame.dlc;
  std::memcpy(raw.data, frame.data.data(), frame.dlc);
  while (true) {
    const ssize_t written = ::write(fd_, &raw, sizeof(raw));
    if (written == static_cast<ssize_t>(sizeof(raw))) {
      ++counters_.frames_tx;
      return hal::Status::ok;
    }
    const int write_errno = written < 0 ? errno : EIO;
    if (write_errno == EINTR) {
      continue;
    }
    if (write_errno != EAGAIN && write_errno != ENOBUFS) {
      ++counters_.tx_dropped;
      return write_errno == ENETDOWN ? hal::Status::closed : hal::Status::io_error;
    }
    const hal::TimeNs remaining_ns = deadline_ns - clock_.now_ns();
    if (remaining_ns <= 0) {
      ++counters_.tx_dropped;
      return hal::Status::timeout;
    }
    // ENOBUFS does not wake poll(); wait in 1 ms steps up to the deadline.
    pollfd waiter{fd_, POLLOUT, 0};
    (void)::poll(&waiter, 1, 1);
  }
}

hal::Status SocketCanBus::receive(hal::CanFrame& frame) noexcept {
  if (fd_ < 0) {
    return hal::Status::closed;
  }
  // Error frames are consumed here; bounded so a storm cannot hold the caller.
  for (int attempt = 0; attempt < 64; ++attempt) {
    can_frame raw{};
    const ssize_t got = ::read(fd_, &raw, sizeof(raw));
    if (got < 0) {
      if (errno == EINTR) {
        continue;
      }
      if (errno == EAGAIN || errno == EWOULDBLOCK) {
        return hal::Status::would_block;
      }
      return errno == ENETDOWN ? hal::Status::closed : hal::Status::io_error;
    }
    if (got != static_cast<ssize_t>(sizeof(raw))) {
      ++counters_.protocol_violations;
      continue;
    }
    if ((raw.can_id & CAN_ERR_FLAG) != 0) {
      std::array<std::uint8_t, 8> data{};
      std::memcpy(data.data(), raw.data, data.size());
      state_ = apply_can_error_frame(raw.can_id & CAN_ERR_MASK, data, state_, counters_);
      continue;
    }
    frame.extended = (raw.can_id & CAN_EFF_FLAG) != 0;
    frame.remote = (raw.can_id & CAN_RTR_FLAG) != 0;
    frame.id = raw.can_id & (frame.extended ? CAN_EFF_MASK : CAN_SFF_MASK);
    frame.dlc = raw.len > 8 ? 8 : raw.len;
    frame.data.fill(0);
    std::memcpy(frame.data.data(), raw.data, frame.dlc);
    ++counters_.frames_rx;
    return hal::Status::ok;
  }
  return hal::Status::would_block;
}

hal::Status SocketCanBus::set_filters(std::span<const hal::CanFilter> filters) noexcept {
  if (fd_ < 0) {
    return hal::Status::closed;
  }
  if (filters.size() > kMaxFilters) {
    return hal::Status::invalid_argument;
  }
  std::array<can_filter, kMaxFilters> raw{};
  for (std::size_t i = 0; i < filters.size(); ++i) {
    raw[i].can_id = filters[i].id | (filters[i].invert ? CAN_INV_FILTER : 0U);
    raw[i].can_mask = filters[i].mask;
  }
  // An empty list would drop everything in the kernel; the HAL means "accept all".
  if (filters.empty()) {
    raw[0] = can_filter{0, 0};
  }
  const auto count = filters.empty() ? std::size_t{1} : filters.size();
  if (::setsockopt(fd_, SOL_CAN_RAW, CAN_RAW_FILTER, raw.data(),
                   static_cast<socklen_t>(count * sizeof(can_filter))) < 0) {
    return hal::Status::io_error;
  }
  return hal::Status::ok;
}

}  // namespace drivers
