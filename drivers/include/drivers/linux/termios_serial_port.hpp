// hal::SerialPort on a termios device (RS-232 adapter or pseudo-terminal):
// raw mode, 1200..115200 baud, 7/8 data bits, parity, 1/2 stop bits,
// non-blocking reads and writes, RTS/DTR through TIOCMSET.
#pragma once

#include <string>
#include <string_view>

#include "hal/serial_port.hpp"

namespace drivers {

class TermiosSerialPort final : public hal::SerialPort {
 public:
  TermiosSerialPort() noexcept = default;
  ~TermiosSerialPort() override;
  TermiosSerialPort(const TermiosSerialPort&) = delete;
  TermiosSerialPort& operator=(const TermiosSerialPort&) = delete;

  // Opens the device non-blocking, without becoming its controlling terminal.
  hal::Status open(std::string_view device_path, std::string& error);
  void close() noexcept;
  int fd() const noexcept { return fd_; }

  hal::Status configure(const hal::SerialConfig& config) noexcept override;
  hal::Status read(std::span<std::uint8_t> buffer, std::size_t& bytes_read) noexcept override;
  hal::Status write(std::span<const std::uint8_t> bytes,
                    std::size_t& bytes_written) noexcept override;
  hal::Status flush() noexcept override;
  // A pseudo-terminal has no modem lines: not_supported.
  hal::Status set_modem_lines(bool rts, bool dtr) noexcept override;

 private:
  int fd_ = -1;
};

// True for the baud rates configure() accepts.
bool is_supported_baud(std::uint32_t baud) noexcept;

}  // namespace drivers
