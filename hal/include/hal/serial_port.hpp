// Byte-stream serial port (RS-232 tracker link). Non-blocking reads and writes
// so the RT loop can drain it every cycle.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>

#include "hal/status.hpp"

namespace hal {

enum class Parity : std::uint8_t { none, even, odd };

struct SerialConfig {
  std::uint32_t baud = 115200;
  std::uint8_t data_bits = 8;
  Parity parity = Parity::none;
  std::uint8_t stop_bits = 1;
};

class SerialPort {
 public:
  virtual ~SerialPort() = default;

  // Applies line settings (raw mode). Configuration time.
  virtual Status configure(const SerialConfig& config) noexcept = 0;

  // Reads what is available into buffer (possibly nothing: would_block).
  // \note real-time safe
  virtual Status read(std::span<std::uint8_t> buffer, std::size_t& bytes_read) noexcept = 0;

  // Writes what fits without blocking.
  // \note real-time safe
  virtual Status write(std::span<const std::uint8_t> bytes,
                       std::size_t& bytes_written) noexcept = 0;

  // Discards unread input and unsent output.
  virtual Status flush() noexcept = 0;

  // Drives RTS and DTR (the Flock of Birds resets on RTS). A backend without
  // modem lines (a pseudo-terminal) returns not_supported.
  virtual Status set_modem_lines(bool rts, bool dtr) noexcept = 0;
};

}  // namespace hal
