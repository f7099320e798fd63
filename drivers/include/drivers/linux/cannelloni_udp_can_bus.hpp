// hal::CanBus over UDP on the loopback interface, in cannelloni's v2 datagram
// format (devices.md §C), so a firmware process and a simulator process can
// share a CAN bus on a machine without kernel CAN (CI, containers).
//
// Datagram: version 2, op code (0 DATA), sequence number, frame count (2
// bytes); then per frame can_id (4 bytes, with the EFF/RTR/ERR flags), len,
// and len data bytes (none for a remote frame). Big-endian. CAN FD frames
// (len | 0x80, then a flags byte) are parsed and skipped: the hand is classic
// CAN. Every send is one datagram of one frame, for the lowest latency.
//
// Only loopback addresses (127.0.0.0/8) are accepted; anything else is refused
// at open() with a message. Malformed datagrams are counted and dropped whole.
//
// Threads: one object is used by one thread at a time; send() and receive()
// are non-blocking system calls on a non-blocking socket and allocate nothing
// after open().
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "hal/can_bus.hpp"

namespace drivers {

constexpr std::uint8_t kCannelloniVersion = 2;
constexpr std::uint8_t kCannelloniOpData = 0;
constexpr std::size_t kCannelloniHeaderBytes = 5;
constexpr std::uint32_t kCanEffFlag = 0x80000000u;
constexpr std::uint32_t kCanRtrFlag = 0x40000000u;
constexpr std::uint32_t kCanErrFlag = 0x20000000u;

// One decoded entry: a data/remote frame, or an error frame (the class bits
// are in frame.id, the details in frame.data as in linux/can/error.h).
struct CannelloniFrame {
  hal::CanFrame frame;
  bool error_frame = false;
};

enum class CannelloniDecodeStatus : std::uint8_t { ok, malformed, not_data };

struct CannelloniDecodeInfo {
  std::uint8_t sequence = 0;
  std::size_t frame_count = 0;  // entries written to the output
  std::size_t fd_frames_skipped = 0;
};

// Writes one datagram holding the frames; returns its size, or 0 if out is
// too small or a frame is invalid (dlc > 8).
std::size_t encode_cannelloni_datagram(std::span<const hal::CanFrame> frames, std::uint8_t sequence,
                                       std::span<std::uint8_t> out) noexcept;

// Validates the whole datagram first: a datagram that is short, has the wrong
// version, a count that does not match its bytes, a len > 8 on a classic
// frame, or more frames than the output holds, is malformed and yields
// nothing. A pure function of its input (fuzzable).
CannelloniDecodeStatus decode_cannelloni_datagram(std::span<const std::uint8_t> datagram,
                                                  std::span<CannelloniFrame> out,
                                                  CannelloniDecodeInfo& info) noexcept;

struct CannelloniUdpConfig {
  std::string local_address = "127.0.0.1";
  std::uint16_t local_port = 0;  // 0: ephemeral (see local_port())
  std::string remote_address = "127.0.0.1";
  std::uint16_t remote_port = 20000;  // cannelloni's usual port
  std::size_t receive_queue_capacity = 512;
};

struct CannelloniCounters {
  std::uint64_t datagrams_rx = 0;
  std::uint64_t datagrams_tx = 0;
  std::uint64_t malformed_datagrams = 0;
  std::uint64_t non_data_datagrams = 0;  // ACK/NACK op codes: not used over UDP here
  std::uint64_t fd_frames_skipped = 0;
  std::uint64_t sequence_gaps = 0;      // datagrams the peer numbered but we never saw
  std::uint64_t foreign_datagrams = 0;  // from a non-loopback source
};

class CannelloniUdpCanBus final : public hal::CanBus {
 public:
  CannelloniUdpCanBus() = default;
  ~CannelloniUdpCanBus() override;
  CannelloniUdpCanBus(const CannelloniUdpCanBus&) = delete;
  CannelloniUdpCanBus& operator=(const CannelloniUdpCanBus&) = delete;

  // Binds the socket. Configuration time. invalid_argument for a
  // non-loopback or unparsable address, io_error if the system refuses;
  // error_message() says which.
  hal::Status open(const CannelloniUdpConfig& config);
  const std::string& error_message() const noexcept { return error_message_; }
  std::uint16_t local_port() const noexcept { return local_port_; }
  // For two ephemeral endpoints that learn each other's port after open().
  void set_remote_port(std::uint16_t port) noexcept;

  // One datagram per frame; timeout if the socket buffer is full.
  // \note non-blocking, allocation-free
  hal::Status send(const hal::CanFrame& frame, hal::TimeNs deadline_ns) noexcept override;
  // \note non-blocking, allocation-free
  hal::Status receive(hal::CanFrame& frame) noexcept override;
  hal::Status set_filters(std::span<const hal::CanFilter> filters) noexcept override;
  hal::CanBusState state() const noexcept override { return state_; }
  hal::CanCounters counters() const noexcept override { return counters_; }
  const CannelloniCounters& transport_counters() const noexcept { return transport_; }

 private:
  bool accepts(const hal::CanFrame& frame) const noexcept;
  void apply_error_frame(const hal::CanFrame& frame) noexcept;
  bool read_one_datagram() noexcept;

  int socket_fd_ = -1;
  std::uint16_t local_port_ = 0;
  std::uint32_t remote_address_be_ = 0;
  std::uint16_t remote_port_ = 0;
  std::uint8_t next_sequence_ = 0;
  bool have_peer_sequence_ = false;
  std::uint8_t expected_peer_sequence_ = 0;
  hal::CanBusState state_ = hal::CanBusState::error_active;
  hal::CanCounters counters_;
  CannelloniCounters transport_;
  std::array<hal::CanFilter, hal::CanBus::kMaxFilters> filters_{};
  std::size_t filter_count_ = 0;
  // Decoded frames waiting for receive(): a ring sized at open().
  std::vector<hal::CanFrame> pending_;
  std::size_t pending_head_ = 0;
  std::size_t pending_count_ = 0;
  std::vector<CannelloniFrame> decoded_;
  std::array<std::uint8_t, 2048> datagram_{};
  std::string error_message_;
};

}  // namespace drivers
