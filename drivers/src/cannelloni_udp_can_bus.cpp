// cannelloni v2 over loopback UDP: the datagram codec and the socket backend.
#include "drivers/linux/cannelloni_udp_can_bus.hpp"

#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <utility>

#include "hal/errno_text.hpp"

namespace drivers {

namespace {

constexpr std::uint8_t kFdLengthFlag = 0x80;
constexpr std::uint32_t kSffMask = 0x7FFu;
constexpr std::uint32_t kEffMask = 0x1FFFFFFFu;
// Error classes and controller details (linux/can/error.h).
constexpr std::uint32_t kErrorClassController = 0x4;
constexpr std::uint32_t kErrorClassBusOff = 0x40;
constexpr std::uint32_t kErrorClassRestarted = 0x100;
constexpr std::uint8_t kControllerWarning = 0x04 | 0x08;
constexpr std::uint8_t kControllerPassive = 0x10 | 0x20;

std::uint32_t read_be32(const std::uint8_t* p) noexcept {
  return (static_cast<std::uint32_t>(p[0]) << 24) | (static_cast<std::uint32_t>(p[1]) << 16) |
         (static_cast<std::uint32_t>(p[2]) << 8) | p[3];
}

void write_be32(std::uint32_t value, std::uint8_t* p) noexcept {
  p[0] = static_cast<std::uint8_t>(value >> 24);
  p[1] = static_cast<std::uint8_t>(value >> 16);
  p[2] = static_cast<std::uint8_t>(value >> 8);
  p[3] = static_cast<std::uint8_t>(value);
}

bool is_loopback(std::uint32_t address_host_order) noexcept {
  return (address_host_order >> 24) == 127;
}

}  // namespace

std::size_t encode_cannelloni_datagram(std::span<const hal::CanFrame> frames, std::uint8_t sequence,
                                       std::span<std::uint8_t> out) noexcept {
  if (out.size() < kCannelloniHeaderBytes || frames.size() > 0xFFFF) {
    return 0;
  }
  out[0] = kCannelloniVersion;
  out[1] = kCannelloniOpData;
  out[2] = sequence;
  out[3] = static_cast<std::uint8_t>(frames.size() >> 8);
  out[4] = static_cast<std::uint8_t>(frames.size());
  std::size_t pos = kCannelloniHeaderBytes;
  for (const hal::CanFrame& frame : frames) {
    if (frame.dlc > 8) {
      return 0;
    }
    const std::size_t data_bytes = frame.remote ? 0 : frame.dlc;
    if (pos + 5 + data_bytes > out.size()) {
      return 0;
    }
    std::uint32_t id =
        frame.extended ? ((frame.id & kEffMask) | kCanEffFlag) : (frame.id & kSffMask);
    if (frame.remote) {
      id |= kCanRtrFlag;
    }
    write_be32(id, &out[pos]);
    out[pos + 4] = frame.dlc;
    pos += 5;
    std::memcpy(&out[pos], frame.data.data(), data_bytes);
    pos += data_bytes;
  }
  return pos;
}

CannelloniDecodeStatus decode_cannelloni_datagram(std::span<const std::uint8_t> datagram,
                                                  std::span<CannelloniFrame> out,
                                                  CannelloniDecodeInfo& info) noexcept {
  info = CannelloniDecodeInfo{};
  if (datagram.size() < kCannelloniHeaderBytes || datagram[0] != kCannelloniVersion) {
    return CannelloniDecodeStatus::malformed;
  }
  if (datagram[1] != kCannelloniOpData) {
    return CannelloniDecodeStatus::not_data;
  }
  info.sequence = datagram[2];
  const std::size_t count = (static_cast<std::size_t>(datagram[3]) << 8) | datagram[4];
  std::size_t pos = kCannelloniHeaderBytes;
  std::size_t written = 0;
  std::size_t fd_skipped = 0;
  for (std::size_t i = 0; i < count; ++i) {
    if (pos + 5 > datagram.size()) {
      return CannelloniDecodeStatus::malformed;
    }
    const std::uint32_t raw_id = read_be32(&datagram[pos]);
    const std::uint8_t len_field = datagram[pos + 4];
    pos += 5;
    const bool fd = (len_field & kFdLengthFlag) != 0;
    const std::size_t len = len_field & 0x7Fu;
    if (fd) {
      pos += 1;  // the FD flags byte
      if (len > 64 || pos > datagram.size()) {
        return CannelloniDecodeStatus::malformed;
      }
    } else if (len > 8) {
      return CannelloniDecodeStatus::malformed;
    }
    const bool remote = (raw_id & kCanRtrFlag) != 0;
    const std::size_t data_bytes = remote ? 0 : len;
    if (pos + data_bytes > datagram.size()) {
      return CannelloniDecodeStatus::malformed;
    }
    if (fd) {
      ++fd_skipped;
      pos += data_bytes;
      continue;
    }
    const bool extended = (raw_id & kCanEffFlag) != 0;
    const bool error = (raw_id & kCanErrFlag) != 0;
    if (!extended && !error && (raw_id & kEffMask) > kSffMask) {
      return CannelloniDecodeStatus::malformed;  // a standard ID with stray bits
    }
    if (written == out.size()) {
      return CannelloniDecodeStatus::malformed;
    }
    CannelloniFrame& entry = out[written++];
    entry = CannelloniFrame{};
    entry.error_frame = error;
    entry.frame.extended = extended;
    entry.frame.remote = remote;
    entry.frame.id = raw_id & (extended || error ? kEffMask : kSffMask);
    entry.frame.dlc = static_cast<std::uint8_t>(len);
    std::memcpy(entry.frame.data.data(), &datagram[pos], data_bytes);
    pos += data_bytes;
  }
  if (pos != datagram.size()) {
    return CannelloniDecodeStatus::malformed;  // trailing bytes: the count lies
  }
  info.frame_count = written;
  info.fd_frames_skipped = fd_skipped;
  return CannelloniDecodeStatus::ok;
}

CannelloniUdpCanBus::~CannelloniUdpCanBus() {
  if (socket_fd_ >= 0) {
    ::close(socket_fd_);
  }
}

hal::Status CannelloniUdpCanBus::open(const CannelloniUdpConfig& config) {
  in_addr local{};
  in_addr remote{};
  for (const auto& [text, address] :
       {std::pair{&config.local_address, &local}, std::pair{&config.remote_address, &remote}}) {
    if (::inet_pton(AF_INET, text->c_str(), address) != 1) {
      error_message_ = "cannelloni: '" + *text + "' is not an IPv4 address";
      return hal::Status::invalid_argument;
    }
    if (!is_loopback(ntohl(address->s_addr))) {
      error_message_ =
          "cannelloni: refusing non-loopback address '" + *text + "' (only 127.0.0.0/8 is allowed)";
      return hal::Status::invalid_argument;
    }
  }
  if (config.receive_queue_capacity == 0) {
    error_message_ = "cannelloni: receive queue capacity must be at least 1";
    return hal::Status::invalid_argument;
  }
  socket_fd_ = ::socket(AF_INET, SOCK_DGRAM | SOCK_NONBLOCK | SOCK_CLOEXEC, 0);
  if (socket_fd_ < 0) {
    error_message_ = std::string("cannelloni: socket: ") + hal::errno_text(errno);
    return hal::Status::io_error;
  }
  sockaddr_in bind_address{};
  bind_address.sin_family = AF_INET;
  bind_address.sin_addr = local;
  bind_address.sin_port = htons(config.local_port);
  if (::bind(socket_fd_, reinterpret_cast<const sockaddr*>(&bind_address), sizeof bind_address) !=
      0) {
    error_message_ = "cannelloni: bind " + config.local_address + ":" +
                     std::to_string(config.local_port) + ": " + hal::errno_text(errno);
    return hal::Status::io_error;
  }
  socklen_t length = sizeof bind_address;
  ::getsockname(socket_fd_, reinterpret_cast<sockaddr*>(&bind_address), &length);
  local_port_ = ntohs(bind_address.sin_port);
  remote_address_be_ = remote.s_addr;
  remote_port_ = config.remote_port;
  pending_.assign(config.receive_queue_capacity, hal::CanFrame{});
  // The largest datagram we read (2048 bytes) holds at most this many frames.
  decoded_.assign((datagram_.size() - kCannelloniHeaderBytes) / 5 + 1, CannelloniFrame{});
  return hal::Status::ok;
}

void CannelloniUdpCanBus::set_remote_port(std::uint16_t port) noexcept {
  remote_port_ = port;
}

hal::Status CannelloniUdpCanBus::send(const hal::CanFrame& frame, hal::TimeNs) noexcept {
  if (socket_fd_ < 0) {
    return hal::Status::closed;
  }
  if (state_ == hal::CanBusState::bus_off) {
    ++counters_.tx_dropped;
    return hal::Status::bus_off;
  }
  std::array<std::uint8_t, kCannelloniHeaderBytes + 13> buffer{};
  const std::size_t size =
      encode_cannelloni_datagram(std::span<const hal::CanFrame>(&frame, 1), next_sequence_, buffer);
  if (size == 0) {
    ++counters_.tx_dropped;
    return hal::Status::invalid_argument;
  }
  sockaddr_in to{};
  to.sin_family = AF_INET;
  to.sin_addr.s_addr = remote_address_be_;
  to.sin_port = htons(remote_port_);
  const ssize_t sent = ::sendto(socket_fd_, buffer.data(), size, MSG_DONTWAIT,
                                reinterpret_cast<const sockaddr*>(&to), sizeof to);
  if (sent != static_cast<ssize_t>(size)) {
    ++counters_.tx_dropped;
    return (errno == EAGAIN || errno == EWOULDBLOCK) ? hal::Status::timeout : hal::Status::io_error;
  }
  ++next_sequence_;
  ++counters_.frames_tx;
  ++transport_.datagrams_tx;
  return hal::Status::ok;
}

bool CannelloniUdpCanBus::accepts(const hal::CanFrame& frame) const noexcept {
  if (filter_count_ == 0) {
    return true;
  }
  for (std::size_t i = 0; i < filter_count_; ++i) {
    const hal::CanFilter& filter = filters_[i];
    const bool match = (frame.id & filter.mask) == (filter.id & filter.mask);
    if (match != filter.invert) {
      return true;
    }
  }
  return false;
}

void CannelloniUdpCanBus::apply_error_frame(const hal::CanFrame& frame) noexcept {
  ++counters_.error_frames;
  if ((frame.id & kErrorClassBusOff) != 0) {
    if (state_ != hal::CanBusState::bus_off) {
      ++counters_.bus_off_events;
    }
    state_ = hal::CanBusState::bus_off;
  } else if ((frame.id & kErrorClassRestarted) != 0) {
    state_ = hal::CanBusState::error_active;
  } else if ((frame.id & kErrorClassController) != 0) {
    ++counters_.controller_problems;
    if ((frame.data[1] & kControllerPassive) != 0) {
      if (state_ != hal::CanBusState::error_passive) {
        ++counters_.error_passive_events;
      }
      state_ = hal::CanBusState::error_passive;
    } else if ((frame.data[1] & kControllerWarning) != 0) {
      state_ = hal::CanBusState::error_warning;
    }
  }
}

bool CannelloniUdpCanBus::read_one_datagram() noexcept {
  sockaddr_in from{};
  socklen_t from_length = sizeof from;
  const ssize_t received = ::recvfrom(socket_fd_, datagram_.data(), datagram_.size(), MSG_TRUNC,
                                      reinterpret_cast<sockaddr*>(&from), &from_length);
  if (received < 0) {
    return false;  // EAGAIN: nothing more; any other error: try next cycle
  }
  ++transport_.datagrams_rx;
  if (!is_loopback(ntohl(from.sin_addr.s_addr))) {
    ++transport_.foreign_datagrams;
    return true;
  }
  if (static_cast<std::size_t>(received) > datagram_.size()) {
    ++transport_.malformed_datagrams;  // truncated by our buffer
    return true;
  }
  CannelloniDecodeInfo info;
  const CannelloniDecodeStatus status = decode_cannelloni_datagram(
      std::span<const std::uint8_t>(datagram_.data(), static_cast<std::size_t>(received)), decoded_,
      info);
  if (status == CannelloniDecodeStatus::not_data) {
    ++transport_.non_data_datagrams;
    return true;
  }
  if (status != CannelloniDecodeStatus::ok) {
    ++transport_.malformed_datagrams;
    return true;
  }
  if (have_peer_sequence_ && info.sequence != expected_peer_sequence_) {
    transport_.sequence_gaps += static_cast<std::uint8_t>(info.sequence - expected_peer_sequence_);
  }
  have_peer_sequence_ = true;
  expected_peer_sequence_ = static_cast<std::uint8_t>(info.sequence + 1);
  transport_.fd_frames_skipped += info.fd_frames_skipped;
  for (std::size_t i = 0; i < info.frame_count; ++i) {
    const CannelloniFrame& entry = decoded_[i];
    if (entry.error_frame) {
      apply_error_frame(entry.frame);
      continue;
    }
    if (!accepts(entry.frame)) {
      continue;
    }
    if (pending_count_ == pending_.size()) {
      ++counters_.rx_overflows;
      continue;
    }
    pending_[(pending_head_ + pending_count_) % pending_.size()] = entry.frame;
    ++pending_count_;
  }
  return true;
}

hal::Status CannelloniUdpCanBus::receive(hal::CanFrame& frame) noexcept {
  if (socket_fd_ < 0) {
    return hal::Status::closed;
  }
  // Bounded: a flood of datagrams without frames cannot hold the caller.
  for (int i = 0; i < 16 && pending_count_ == 0; ++i) {
    if (!read_one_datagram()) {
      break;
    }
  }
  if (pending_count_ == 0) {
    return hal::Status::would_block;
  }
  frame = pending_[pending_head_];
  pending_head_ = (pending_head_ + 1) % pending_.size();
  --pending_count_;
  ++counters_.frames_rx;
  return hal::Status::ok;
}

hal::Status CannelloniUdpCanBus::set_filters(std::span<const hal::CanFilter> filters) noexcept {
  if (filters.size() > filters_.size()) {
    return hal::Status::invalid_argument;
  }
  std::copy(filters.begin(), filters.end(), filters_.begin());
  filter_count_ = filters.size();
  return hal::Status::ok;
}

}  // namespace drivers
