// The device end of a pseudo-terminal as a hal::SerialPort, so the tracker
// simulator can feed a real serial driver (handctl tracker-echo, real-time
// runs): the simulator owns the master side, the client opens slave_path().
// The slave is kept open in raw mode so that nothing the simulator writes is
// echoed back before the client has set its own line settings, and so that
// reads on the master do not fail while no client is attached.
#pragma once

#include <string>

#include "hal/serial_port.hpp"

namespace sim {

class PtySerialPort final : public hal::SerialPort {
 public:
  PtySerialPort() = default;
  ~PtySerialPort() override;
  PtySerialPort(const PtySerialPort&) = delete;
  PtySerialPort& operator=(const PtySerialPort&) = delete;

  // Creates the pseudo-terminal (non-blocking master). Configuration time;
  // on failure error_message() says what the system refused.
  hal::Status open() noexcept;
  const std::string& slave_path() const noexcept { return slave_path_; }
  const std::string& error_message() const noexcept { return error_message_; }

  // Line settings belong to the client on the slave side: accepted, unused.
  hal::Status configure(const hal::SerialConfig& config) noexcept override;
  // \note non-blocking
  hal::Status read(std::span<std::uint8_t> buffer, std::size_t& bytes_read) noexcept override;
  // \note non-blocking
  hal::Status write(std::span<const std::uint8_t> bytes,
                    std::size_t& bytes_written) noexcept override;
  hal::Status flush() noexcept override;
  // A pseudo-terminal has no modem lines.
  hal::Status set_modem_lines(bool rts, bool dtr) noexcept override;

 private:
  int master_fd_ = -1;
  int slave_fd_ = -1;
  std::string slave_path_;
  std::string error_message_;
};

}  // namespace sim
