// An in-process serial link: two hal::SerialPort endpoints joined by one
// fixed-capacity byte ring per direction, for lockstep runs (the firmware's
// Flock parser on the host end, the tracker simulator on the device end).
//
// Threads: each ring is a lock-free single-producer/single-consumer queue, so
// the two ends may run on two threads (one thread per end); reads and writes
// are wait-free and allocate nothing after construction.
#pragma once

#include <atomic>
#include <boost/lockfree/spsc_queue.hpp>
#include <cstddef>
#include <cstdint>
#include <span>

#include "hal/serial_port.hpp"

namespace sim {

class SerialPipe;

class SerialPipeEnd final : public hal::SerialPort {
 public:
  hal::Status configure(const hal::SerialConfig& config) noexcept override;
  // \note real-time safe
  hal::Status read(std::span<std::uint8_t> buffer, std::size_t& bytes_read) noexcept override;
  // Writes what fits; the rest is counted in bytes_refused().
  // \note real-time safe
  hal::Status write(std::span<const std::uint8_t> bytes,
                    std::size_t& bytes_written) noexcept override;
  // Discards unread input.
  hal::Status flush() noexcept override;
  hal::Status set_modem_lines(bool rts, bool dtr) noexcept override;

  // The modem lines the other end drives (the tracker watches RTS).
  bool peer_rts() const noexcept;
  bool peer_dtr() const noexcept;
  const hal::SerialConfig& config() const noexcept { return config_; }
  std::uint64_t bytes_refused() const noexcept {
    return bytes_refused_.load(std::memory_order_relaxed);
  }

 private:
  friend class SerialPipe;
  using Ring = boost::lockfree::spsc_queue<std::uint8_t>;
  SerialPipeEnd(Ring& incoming, Ring& outgoing) noexcept
      : incoming_(incoming), outgoing_(outgoing) {}

  Ring& incoming_;
  Ring& outgoing_;
  const SerialPipeEnd* peer_ = nullptr;
  hal::SerialConfig config_;
  std::atomic<bool> rts_{false};
  std::atomic<bool> dtr_{false};
  std::atomic<std::uint64_t> bytes_refused_{0};
};

class SerialPipe {
 public:
  explicit SerialPipe(std::size_t capacity_bytes = 4096);
  SerialPipe(const SerialPipe&) = delete;
  SerialPipe& operator=(const SerialPipe&) = delete;

  SerialPipeEnd& host_end() noexcept { return host_; }
  SerialPipeEnd& device_end() noexcept { return device_; }

 private:
  SerialPipeEnd::Ring host_to_device_;
  SerialPipeEnd::Ring device_to_host_;
  SerialPipeEnd host_;
  SerialPipeEnd device_;
};

}  // namespace sim
