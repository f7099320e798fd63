// termios backend for the tracker link.
#include "drivers/linux/termios_serial_port.hpp"

#include <fcntl.h>
#include <sys/ioctl.h>
#include <termios.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "hal/errno_text.hpp"

namespace drivers {
namespace {

speed_t speed_for(std::uint32_t baud) noexcept {
  switch (baud) {
    case 1200:
      return B1200;
    case 2400:
      return B2400;
    case 4800:
      return B4800;
    case 9600:
      return B9600;
    case 19200:
      return B19200;
    case 38400:
      return B38400;
    case 57600:
      return B57600;
    case 115200:
      return B115200;
    default:
      return B0;
  }
}

}  // namespace

bool is_supported_baud(std::uint32_t baud) noexcept {
  return speed_for(baud) != B0;
}

TermiosSerialPort::~TermiosSerialPort() {
  close();
}

void TermiosSerialPort::close() noexcept {
  if (fd_ >= 0) {
    ::close(fd_);
    fd_ = -1;
  }
}

hal::Status TermiosSerialPort::open(std::string_view device_path, std::string& error) {
  close();
  const std::string path(device_path);
  const int fd = ::open(path.c_str(), O_RDWR | O_NOCTTY | O_NONBLOCK | O_CLOEXEC);
  if (fd < 0) {
    error = "cannot open serial device '" + path + "': " + hal::errno_text(errno);
    return errno == ENOENT ? hal::Status::closed : hal::Status::io_error;
  }
  if (::isatty(fd) == 0) {
    error = "'" + path + "' is not a terminal device";
    ::close(fd);
    return hal::Status::invalid_argument;
  }
  fd_ = fd;
  return hal::Status::ok;
}

hal::Status TermiosSerialPort::configure(const hal::SerialConfig& config) noexcept {
  if (fd_ < 0) {
    return hal::Status::closed;
  }
  const speed_t speed = speed_for(config.baud);
  if (speed == B0 || (config.data_bits != 7 && config.data_bits != 8) ||
      (config.stop_bits != 1 && config.stop_bits != 2)) {
    return hal::Status::invalid_argument;
  }
  termios settings{};
  if (::tcgetattr(fd_, &settings) != 0) {
    return hal::Status::io_error;
  }
  ::cfmakeraw(&settings);
  settings.c_cflag &= ~static_cast<tcflag_t>(CSIZE | CSTOPB | PARENB | PARODD | CRTSCTS);
  settings.c_cflag |= CLOCAL | CREAD | (config.data_bits == 8 ? CS8 : CS7);
  if (config.stop_bits == 2) {
    settings.c_cflag |= CSTOPB;
  }
  if (config.parity != hal::Parity::none) {
    settings.c_cflag |= PARENB;
    if (config.parity == hal::Parity::odd) {
      settings.c_cflag |= PARODD;
    }
  }
  settings.c_cc[VMIN] = 0;
  settings.c_cc[VTIME] = 0;
  if (::cfsetispeed(&settings, speed) != 0 || ::cfsetospeed(&settings, speed) != 0 ||
      ::tcsetattr(fd_, TCSANOW, &settings) != 0) {
    return hal::Status::io_error;
  }
  return hal::Status::ok;
}

hal::Status TermiosSerialPort::read(std::span<std::uint8_t> buffer,
                                    std::size_t& bytes_read) noexcept {
  bytes_read = 0;
  if (fd_ < 0) {
    return hal::Status::closed;
  }
  while (true) {
    const ssize_t got = ::read(fd_, buffer.data(), buffer.size());
    if (got > 0) {
      bytes_read = static_cast<std::size_t>(got);
      return hal::Status::ok;
    }
    if (got == 0) {
      return hal::Status::would_block;  // raw mode with VMIN 0: nothing there
    }
    if (errno == EINTR) {
      continue;
    }
    if (errno == EAGAIN || errno == EWOULDBLOCK) {
      return hal::Status::would_block;
    }
    // A pty master closed by its peer reads EIO.
    return errno == EIO ? hal::Status::closed : hal::Status::io_error;
  }
}

hal::Status TermiosSerialPort::write(std::span<const std::uint8_t> bytes,
                                     std::size_t& bytes_written) noexcept {
  bytes_written = 0;
  if (fd_ < 0) {
    return hal::Status::closed;
  }
  while (true) {
    const ssize_t put = ::write(fd_, bytes.data(), bytes.size());
    if (put >= 0) {
      bytes_written = static_cast<std::size_t>(put);
      return hal::Status::ok;
    }
    if (errno == EINTR) {
      continue;
    }
    if (errno == EAGAIN || errno == EWOULDBLOCK) {
      return hal::Status::would_block;
    }
    return errno == EIO ? hal::Status::closed : hal::Status::io_error;
  }
}

hal::Status TermiosSerialPort::flush() noexcept {
  if (fd_ < 0) {
    return hal::Status::closed;
  }
  return ::tcflush(fd_, TCIOFLUSH) == 0 ? hal::Status::ok : hal::Status::io_error;
}

hal::Status TermiosSerialPort::set_modem_lines(bool rts, bool dtr) noexcept {
  if (fd_ < 0) {
    return hal::Status::closed;
  }
  int lines = 0;
  if (::ioctl(fd_, TIOCMGET, &lines) != 0) {
    return (errno == ENOTTY || errno == EINVAL) ? hal::Status::not_supported
                                                : hal::Status::io_error;
  }
  lines = rts ? (lines | TIOCM_RTS) : (lines & ~TIOCM_RTS);
  lines = dtr ? (lines | TIOCM_DTR) : (lines & ~TIOCM_DTR);
  if (::ioctl(fd_, TIOCMSET, &lines) != 0) {
    return (errno == ENOTTY || errno == EINVAL) ? hal::Status::not_supported
                                                : hal::Status::io_error;
  }
  return hal::Status::ok;
}

}  // namespace drivers
