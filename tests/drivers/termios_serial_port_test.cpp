// termios backend on a pseudo-terminal: raw bytes both ways, configuration
// checks, and modem-line calls a pty rejects reported as not_supported.
#include "drivers/linux/termios_serial_port.hpp"

#include <fcntl.h>
#include <gtest/gtest.h>
#include <stdlib.h>
#include <unistd.h>

#include <array>
#include <string>

namespace {

struct Pty {
  int master = -1;
  std::string slave_path;
  Pty() {
    master = ::posix_openpt(O_RDWR | O_NOCTTY);
    if (master >= 0 && ::grantpt(master) == 0 && ::unlockpt(master) == 0) {
      slave_path = ::ptsname(master);
    }
  }
  ~Pty() {
    if (master >= 0) {
      ::close(master);
    }
  }
};

}  // namespace

TEST(TermiosSerialPort, CarriesRawBytesBothWaysOnAPty) {
  Pty pty;
  ASSERT_FALSE(pty.slave_path.empty());
  drivers::TermiosSerialPort port;
  std::string error;
  ASSERT_EQ(port.open(pty.slave_path, error), hal::Status::ok) << error;
  ASSERT_EQ(port.configure({115200, 8, hal::Parity::none, 2}), hal::Status::ok);
  std::array<std::uint8_t, 16> buffer{};
  std::size_t got = 0;
  EXPECT_EQ(port.read(buffer, got), hal::Status::would_block);
  // Bytes a cooked terminal would eat: CR, ^C, ^D, 0xFF, NUL.
  const std::array<std::uint8_t, 6> raw{0x0D, 0x03, 0x04, 0xFF, 0x00, 0x80};
  ASSERT_EQ(::write(pty.master, raw.data(), raw.size()), static_cast<ssize_t>(raw.size()));
  std::size_t total = 0;
  for (int attempt = 0; attempt < 1000 && total < raw.size(); ++attempt) {
    if (port.read(std::span(buffer).subspan(total), got) == hal::Status::ok) {
      total += got;
    } else {
      ::usleep(1000);
    }
  }
  ASSERT_EQ(total, raw.size());
  for (std::size_t i = 0; i < raw.size(); ++i) {
    EXPECT_EQ(buffer[i], raw[i]) << "byte " << i;
  }
  const std::array<std::uint8_t, 2> command{'Y', '@'};
  std::size_t written = 0;
  ASSERT_EQ(port.write(command, written), hal::Status::ok);
  EXPECT_EQ(written, 2u);
  std::array<std::uint8_t, 4> echoed{};
  ssize_t read_back = -1;
  for (int attempt = 0; attempt < 1000 && read_back <= 0; ++attempt) {
    read_back = ::read(pty.master, echoed.data(), echoed.size());
    if (read_back <= 0) {
      ::usleep(1000);
    }
  }
  ASSERT_EQ(read_back, 2);
  EXPECT_EQ(echoed[0], 'Y');
  EXPECT_EQ(echoed[1], '@');
}

TEST(TermiosSerialPort, ModemLinesOnAPtyAreNotSupported) {
  Pty pty;
  ASSERT_FALSE(pty.slave_path.empty());
  drivers::TermiosSerialPort port;
  std::string error;
  ASSERT_EQ(port.open(pty.slave_path, error), hal::Status::ok) << error;
  EXPECT_EQ(port.set_modem_lines(true, false), hal::Status::not_supported);
}

TEST(TermiosSerialPort, RejectsUnsupportedSettings) {
  Pty pty;
  drivers::TermiosSerialPort port;
  std::string error;
  ASSERT_EQ(port.open(pty.slave_path, error), hal::Status::ok) << error;
  EXPECT_EQ(port.configure({230400, 8, hal::Parity::none, 1}), hal::Status::invalid_argument);
  EXPECT_EQ(port.configure({9600, 5, hal::Parity::none, 1}), hal::Status::invalid_argument);
  EXPECT_EQ(port.configure({9600, 8, hal::Parity::none, 3}), hal::Status::invalid_argument);
  EXPECT_EQ(port.configure({9600, 8, hal::Parity::even, 1}), hal::Status::ok);
}

TEST(TermiosSerialPort, OpeningAMissingOrNonTerminalDeviceSaysWhich) {
  drivers::TermiosSerialPort port;
  std::string error;
  EXPECT_EQ(port.open("/dev/nonexistent-tty", error), hal::Status::closed);
  EXPECT_NE(error.find("/dev/nonexistent-tty"), std::string::npos) << error;
  EXPECT_EQ(port.open("/dev/null", error), hal::Status::invalid_argument);
  EXPECT_NE(error.find("not a terminal"), std::string::npos) << error;
}
