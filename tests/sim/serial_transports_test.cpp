// The tracker's two transports: the in-process serial pipe and the
// pseudo-terminal a real serial driver opens.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <chrono>
#include <thread>
#include <vector>

#include "sim/pty_serial_port.hpp"
#include "sim/serial_pipe.hpp"

namespace {

using Bytes = std::vector<std::uint8_t>;

TEST(SerialPipe, BytesWrittenAtOneEndAreReadAtTheOther) {
  sim::SerialPipe pipe(16);
  const Bytes message = {1, 2, 3, 4};
  std::size_t written = 0;
  ASSERT_EQ(pipe.device_end().write(message, written), hal::Status::ok);
  EXPECT_EQ(written, 4u);
  std::uint8_t buffer[8];
  std::size_t read = 0;
  ASSERT_EQ(pipe.host_end().read(buffer, read), hal::Status::ok);
  EXPECT_EQ(Bytes(buffer, buffer + read), message);
  EXPECT_EQ(pipe.host_end().read(buffer, read), hal::Status::would_block);
  EXPECT_EQ(pipe.device_end().read(buffer, read), hal::Status::would_block);
}

TEST(SerialPipe, FullPipeWritesWhatFitsAndCountsTheRest) {
  sim::SerialPipe pipe(8);
  const Bytes message(12, 0x55);
  std::size_t written = 0;
  EXPECT_EQ(pipe.host_end().write(message, written), hal::Status::ok);
  EXPECT_EQ(written, 8u);
  EXPECT_EQ(pipe.host_end().bytes_refused(), 4u);
  EXPECT_EQ(pipe.host_end().write(message, written), hal::Status::would_block);
}

TEST(SerialPipe, FlushDiscardsUnreadInputAndModemLinesReachThePeer) {
  sim::SerialPipe pipe(16);
  std::size_t written = 0;
  pipe.device_end().write(Bytes{9, 9}, written);
  pipe.host_end().flush();
  std::uint8_t buffer[4];
  std::size_t read = 0;
  EXPECT_EQ(pipe.host_end().read(buffer, read), hal::Status::would_block);
  EXPECT_EQ(pipe.host_end().set_modem_lines(true, false), hal::Status::ok);
  EXPECT_TRUE(pipe.device_end().peer_rts());
  EXPECT_FALSE(pipe.device_end().peer_dtr());
}

TEST(PtySerialPort, ClientOnTheSlavePathTalksToTheSimulator) {
  sim::PtySerialPort port;
  if (port.open() != hal::Status::ok) {
    GTEST_SKIP() << "no pseudo-terminals here: " << port.error_message();
  }
  ASSERT_FALSE(port.slave_path().empty());
  const int client = ::open(port.slave_path().c_str(), O_RDWR | O_NOCTTY | O_NONBLOCK);
  ASSERT_GE(client, 0) << port.slave_path();
  const Bytes record = {0x80, 0x01, 0x7F, 0x0A, 0x0D, 0x03};  // CR/LF must pass untouched
  std::size_t written = 0;
  ASSERT_EQ(port.write(record, written), hal::Status::ok);
  EXPECT_EQ(written, record.size());
  Bytes received;
  for (int i = 0; i < 1000 && received.size() < record.size(); ++i) {
    std::uint8_t buffer[16];
    const ssize_t n = ::read(client, buffer, sizeof buffer);
    if (n > 0) {
      received.insert(received.end(), buffer, buffer + n);
    } else {
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
    }
  }
  EXPECT_EQ(received, record);
  const std::uint8_t command = '@';
  ASSERT_EQ(::write(client, &command, 1), 1);
  std::uint8_t buffer[4];
  std::size_t read = 0;
  hal::Status status = hal::Status::would_block;
  for (int i = 0; i < 1000 && status != hal::Status::ok; ++i) {
    status = port.read(buffer, read);
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  ASSERT_EQ(status, hal::Status::ok);
  EXPECT_EQ(read, 1u);
  EXPECT_EQ(buffer[0], '@');
  EXPECT_EQ(port.set_modem_lines(true, true), hal::Status::not_supported);
  ::close(client);
}

}  // namespace
