// Pseudo-terminal master as the tracker simulator's serial port.
#include "sim/pty_serial_port.hpp"

#include <fcntl.h>
#include <termios.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>

#include "hal/errno_text.hpp"

namespace sim {

PtySerialPort::~PtySerialPort() {
  if (slave_fd_ >= 0) {
    ::close(slave_fd_);
  }
  if (master_fd_ >= 0) {
    ::close(master_fd_);
  }
}

hal::Status PtySerialPort::open() noexcept {
  const auto fail = [this](const char* what) {
    error_message_ = std::string(what) + ": " + hal::errno_text(errno);
    return hal::Status::io_error;
  };
  master_fd_ = ::posix_openpt(O_RDWR | O_NOCTTY | O_NONBLOCK);
  if (master_fd_ < 0) {
    return fail("posix_openpt");
  }
  if (::grantpt(master_fd_) != 0) {
    return fail("grantpt");
  }
  if (::unlockpt(master_fd_) != 0) {
    return fail("unlockpt");
  }
  char name[256];
  if (::ptsname_r(master_fd_, name, sizeof name) != 0) {
    return fail("ptsname_r");
  }
  slave_path_ = name;
  slave_fd_ = ::open(name, O_RDWR | O_NOCTTY | O_NONBLOCK);
  if (slave_fd_ < 0) {
    return fail(name);
  }
  termios settings{};
  if (::tcgetattr(slave_fd_, &settings) != 0) {
    return fail("tcgetattr");
  }
  ::cfmakeraw(&settings);
  if (::tcsetattr(slave_fd_, TCSANOW, &settings) != 0) {
    return fail("tcsetattr");
  }
  return hal::Status::ok;
}

hal::Status PtySerialPort::configure(const hal::SerialConfig&) noexcept {
  return master_fd_ >= 0 ? hal::Status::ok : hal::Status::closed;
}

hal::Status PtySerialPort::read(std::span<std::uint8_t> buffer, std::size_t& bytes_read) noexcept {
  bytes_read = 0;
  if (master_fd_ < 0) {
    return hal::Status::closed;
  }
  const ssize_t result = ::read(master_fd_, buffer.data(), buffer.size());
  if (result > 0) {
    bytes_read = static_cast<std::size_t>(result);
    return hal::Status::ok;
  }
  if (result < 0 && (errno == EAGAIN || errno == EWOULDBLOCK || errno == EINTR)) {
    return hal::Status::would_block;
  }
  return result == 0 ? hal::Status::would_block : hal::Status::io_error;
}

hal::Status PtySerialPort::write(std::span<const std::uint8_t> bytes,
                                 std::size_t& bytes_written) noexcept {
  bytes_written = 0;
  if (master_fd_ < 0) {
    return hal::Status::closed;
  }
  const ssize_t result = ::write(master_fd_, bytes.data(), bytes.size());
  if (result >= 0) {
    bytes_written = static_cast<std::size_t>(result);
    return hal::Status::ok;
  }
  if (errno == EAGAIN || errno == EWOULDBLOCK || errno == EINTR) {
    return hal::Status::would_block;
  }
  return hal::Status::io_error;
}

hal::Status PtySerialPort::flush() noexcept {
  if (master_fd_ < 0) {
    return hal::Status::closed;
  }
  return ::tcflush(master_fd_, TCIOFLUSH) == 0 ? hal::Status::ok : hal::Status::io_error;
}

hal::Status PtySerialPort::set_modem_lines(bool, bool) noexcept {
  return hal::Status::not_supported;
}

}  // namespace sim
