// The device parsers' allocation bound (issue 18): zero. Each parser of
// bytes from a device (Flock records, Barrett frames, cannelloni datagrams,
// SocketCAN error frames) takes 10^5 random inputs, from valid-looking to
// garbage, on the RT thread's terms: not one allocation. The text and
// evdev command inputs have their own polling tests (command_input_test.cpp).
#include <gtest/gtest.h>

#include <array>
#include <cstdint>
#include <random>
#include <span>

#include "drivers/barrett/frame_codec.hpp"
#include "drivers/flock/record_parser.hpp"
#include "drivers/linux/cannelloni_udp_can_bus.hpp"
#include "drivers/linux/socketcan_error_frames.hpp"
#include "test_support/allocation_counter.hpp"

namespace {

constexpr int kInputs = 100'000;

TEST(DeviceParsersAllocation, FlockRecordsOfAnyBytesAllocateNothing) {
  std::mt19937 rng(1);
  drivers::flock::RecordParser angles({drivers::flock::RecordFormat::position_angles});
  drivers::flock::ParserConfig matrix_config;
  matrix_config.format = drivers::flock::RecordFormat::position_matrix;
  drivers::flock::RecordParser matrix(matrix_config);
  std::array<drivers::flock::RawRecord, 4> out{};
  std::array<std::uint8_t, 64> bytes{};
  std::size_t records = 0;
  const test_support::AllocationScope scope;
  for (int input = 0; input < kInputs; ++input) {
    const std::size_t size = rng() % bytes.size();
    for (std::size_t i = 0; i < size; ++i) {
      // Phasing bits set now and then, so records do form.
      bytes[i] = static_cast<std::uint8_t>(i % 12 == 0 ? 0x80 | (rng() & 0x7F) : rng() & 0x7F);
    }
    std::size_t consumed = 0;
    records += drivers::flock::parse_bytes(input % 2 == 0 ? angles : matrix,
                                           std::span(bytes.data(), size), out, consumed);
  }
  EXPECT_EQ(scope.allocations(), 0U);
  EXPECT_GT(records, 0U);
}

TEST(DeviceParsersAllocation, BarrettFramesOfAnyShapeAllocateNothing) {
  std::mt19937 rng(2);
  std::size_t unexpected = 0;
  const test_support::AllocationScope scope;
  for (int input = 0; input < kInputs; ++input) {
    hal::CanFrame frame;
    frame.id = rng() & 0x7FF;
    frame.dlc = static_cast<std::uint8_t>(rng() % 9);
    frame.remote = rng() % 16 == 0;
    for (std::uint8_t& byte : frame.data) {
      byte = static_cast<std::uint8_t>(rng());
    }
    const drivers::barrett::DecodedFrame decoded = drivers::barrett::decode_puck_frame(frame);
    unexpected += decoded.kind == drivers::barrett::FrameKind::unexpected ? 1 : 0;
    (void)drivers::barrett::decode_packed_torque(frame);
  }
  EXPECT_EQ(scope.allocations(), 0U);
  EXPECT_GT(unexpected, 0U);
  EXPECT_LT(unexpected, static_cast<std::size_t>(kInputs));
}

TEST(DeviceParsersAllocation, CannelloniDatagramsAllocateNothing) {
  std::mt19937 rng(3);
  std::array<std::uint8_t, 256> datagram{};
  std::array<drivers::CannelloniFrame, 32> frames{};
  std::size_t decoded = 0;
  const test_support::AllocationScope scope;
  for (int input = 0; input < kInputs; ++input) {
    const std::size_t size = rng() % datagram.size();
    for (std::size_t i = 0; i < size; ++i) {
      datagram[i] = static_cast<std::uint8_t>(rng());
    }
    if (size >= 5 && input % 2 == 0) {  // a v2 data header: version 2, op 0
      datagram[0] = 2;
      datagram[1] = 0;
      datagram[3] = 0;
      datagram[4] = static_cast<std::uint8_t>(rng() % 4);
    }
    drivers::CannelloniDecodeInfo info;
    if (drivers::decode_cannelloni_datagram(std::span(datagram.data(), size), frames, info) ==
        drivers::CannelloniDecodeStatus::ok) {
      decoded += info.frame_count;
    }
  }
  EXPECT_EQ(scope.allocations(), 0U);
  EXPECT_GT(decoded, 0U);
}

TEST(DeviceParsersAllocation, SocketCanErrorFramesAllocateNothing) {
  std::mt19937 rng(4);
  hal::CanBusState state = hal::CanBusState::error_active;
  hal::CanCounters counters;
  const test_support::AllocationScope scope;
  for (int input = 0; input < kInputs; ++input) {
    std::array<std::uint8_t, 8> data{};
    for (std::uint8_t& byte : data) {
      byte = static_cast<std::uint8_t>(rng());
    }
    state = drivers::apply_can_error_frame(rng() & 0x1FFFFFFF, data, state, counters);
  }
  EXPECT_EQ(scope.allocations(), 0U);
  EXPECT_EQ(counters.error_frames, static_cast<std::uint64_t>(kInputs));
}

}  // namespace
