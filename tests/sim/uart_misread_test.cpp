// The wrong-baud UART model: the right rate reads what was sent; a wrong
// one reads something else, with framing errors, never more than its buffer.
#include "sim/uart_misread.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cstdint>
#include <limits>
#include <vector>

namespace {

std::vector<std::uint8_t> misread(const std::vector<std::uint8_t>& sent, double ratio,
                                  std::size_t capacity = 256) {
  std::vector<std::uint8_t> out(capacity);
  out.resize(sim::uart_misread(sent, ratio, out));
  return out;
}

const std::vector<std::uint8_t> kRecord = {0x80, 0x12, 0x34, 0x7F, 0x00, 0x55,
                                           0xAA, 0xFF, 0x01, 0x40, 0x3C, 0x0F};

TEST(UartMisread, TheRightBaudRateReadsEveryByte) {
  EXPECT_EQ(misread(kRecord, 1.0), kRecord);
}

TEST(UartMisread, ASlightlyFastReceiverStillReadsEveryByte) {
  // 2 % is within what 8N1 tolerates (half a bit over ten bits).
  EXPECT_EQ(misread(kRecord, 1.02), kRecord);
}

TEST(UartMisread, A9600BaudUnitReadAt115200GivesFramingErrorsNotTheRecord) {
  const std::vector<std::uint8_t> read = misread(kRecord, 12.0);
  EXPECT_NE(read, kRecord);
  // Each sent bit lasts 12 received bits: mostly 0x00 (framing errors, a
  // low line) and 0xFF-like runs, far more bytes than were sent.
  EXPECT_GT(read.size(), kRecord.size());
  std::size_t zeros = 0;
  for (const std::uint8_t byte : read) {
    zeros += byte == 0 ? 1 : 0;
  }
  EXPECT_GT(zeros, read.size() / 2);
}

TEST(UartMisread, ASlowReceiverReadsFewerBytes) {
  const std::vector<std::uint8_t> read = misread(kRecord, 1.0 / 3.0);
  EXPECT_LT(read.size(), kRecord.size());
  EXPECT_NE(read, kRecord);
}

TEST(UartMisread, TheOutputIsCutAtItsCapacityAndBadRatiosReadNothing) {
  EXPECT_EQ(misread(kRecord, 12.0, 5).size(), 5U);
  EXPECT_TRUE(misread(kRecord, 0.0).empty());
  EXPECT_TRUE(misread(kRecord, -1.0).empty());
  EXPECT_TRUE(misread(kRecord, std::numeric_limits<double>::quiet_NaN()).empty());
  EXPECT_TRUE(misread({}, 1.0).empty());
}

}  // namespace
