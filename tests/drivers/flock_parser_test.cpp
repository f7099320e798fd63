// Flock record parser against crafted byte streams, each with a sentinel
// record slot past the expected output.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <numbers>
#include <vector>

#include "drivers/flock/pose_conversion.hpp"
#include "drivers/flock/record_parser.hpp"
#include "flock_test_records.hpp"

namespace flock_driver = drivers::flock;

namespace {

constexpr std::int16_t kSentinel = 0x5A5A;

struct Parsed {
  std::vector<flock_driver::RawRecord> records;
  flock_driver::ParserCounters counters;
  bool sentinel_intact = true;
};

// Parses bytes in chunks of chunk_size into an output with one slot more
// than expected, pre-filled with a sentinel.
Parsed parse(const std::vector<std::uint8_t>& bytes, std::size_t expected_records,
             std::size_t chunk_size = 1000,
             flock_driver::ParserConfig config = flock_driver::ParserConfig{}) {
  flock_driver::RecordParser parser(config);
  std::vector<flock_driver::RawRecord> out(expected_records + 1);
  for (auto& record : out) {
    record.words.fill(kSentinel);
  }
  std::size_t written = 0;
  for (std::size_t offset = 0; offset < bytes.size(); offset += chunk_size) {
    const std::size_t length = std::min(chunk_size, bytes.size() - offset);
    std::size_t consumed = 0;
    written += flock_driver::parse_bytes(
        parser, std::span<const std::uint8_t>(bytes.data() + offset, length),
        std::span<flock_driver::RawRecord>(out.data() + written, out.size() - written), consumed);
    EXPECT_EQ(consumed, length);
  }
  Parsed parsed;
  parsed.records.assign(out.begin(), out.begin() + static_cast<std::ptrdiff_t>(written));
  parsed.counters = parser.counters();
  for (std::int16_t word : out[expected_records].words) {
    parsed.sentinel_intact = parsed.sentinel_intact && word == kSentinel;
  }
  return parsed;
}

std::vector<std::int16_t> sample_words(std::int16_t base) {
  return {static_cast<std::int16_t>(base), 4, -8, 16384, -32768, 32764};
}

void append(std::vector<std::uint8_t>& to, const std::vector<std::uint8_t>& bytes) {
  to.insert(to.end(), bytes.begin(), bytes.end());
}

}  // namespace

TEST(FlockParser, DecodesAWholeRecordToFourteenBitWords) {
  const Parsed parsed = parse(test_flock::record_bytes(sample_words(1000)), 1);
  ASSERT_EQ(parsed.records.size(), 1u);
  const auto& words = parsed.records[0].words;
  EXPECT_EQ(words[0], 1000);
  EXPECT_EQ(words[1], 4);
  EXPECT_EQ(words[2], -8);
  EXPECT_EQ(words[3], 16384);
  EXPECT_EQ(words[4], -32768);
  EXPECT_EQ(words[5], 32764);
  EXPECT_EQ(parsed.counters.records, 1u);
  EXPECT_EQ(parsed.counters.resyncs, 0u);
  EXPECT_EQ(parsed.counters.bytes_dropped, 0u);
  EXPECT_TRUE(parsed.sentinel_intact);
}

TEST(FlockParser, OneRecordSplitOverManyReads) {
  std::vector<std::uint8_t> bytes;
  for (int i = 0; i < 3; ++i) {
    append(bytes, test_flock::record_bytes(sample_words(static_cast<std::int16_t>(100 * i))));
  }
  const Parsed parsed = parse(bytes, 3, 1);
  ASSERT_EQ(parsed.records.size(), 3u);
  EXPECT_EQ(parsed.records[2].words[0], 200);
  EXPECT_EQ(parsed.counters.bytes_dropped, 0u);
  EXPECT_TRUE(parsed.sentinel_intact);
  const Parsed odd_chunks = parse(bytes, 3, 5);
  EXPECT_EQ(odd_chunks.records.size(), 3u);
  EXPECT_TRUE(odd_chunks.sentinel_intact);
}

TEST(FlockParser, GarbagePrefixIsDroppedAndCountedAsOneResync) {
  std::vector<std::uint8_t> bytes{0x01, 0x22, 0x7F, 0x00};
  append(bytes, test_flock::record_bytes(sample_words(64)));
  const Parsed parsed = parse(bytes, 1);
  ASSERT_EQ(parsed.records.size(), 1u);
  EXPECT_EQ(parsed.records[0].words[0], 64);
  EXPECT_EQ(parsed.counters.bytes_dropped, 4u);
  EXPECT_EQ(parsed.counters.resyncs, 1u);
  EXPECT_TRUE(parsed.sentinel_intact);
}

TEST(FlockParser, ADroppedByteLosesOnlyThatRecord) {
  std::vector<std::uint8_t> bytes = test_flock::record_bytes(sample_words(8));
  std::vector<std::uint8_t> damaged = test_flock::record_bytes(sample_words(12));
  damaged.erase(damaged.begin() + 5);
  append(bytes, damaged);
  append(bytes, test_flock::record_bytes(sample_words(16)));
  const Parsed parsed = parse(bytes, 2);
  ASSERT_EQ(parsed.records.size(), 2u);
  EXPECT_EQ(parsed.records[0].words[0], 8);
  EXPECT_EQ(parsed.records[1].words[0], 16);
  EXPECT_EQ(parsed.counters.bytes_dropped, 11u);
  EXPECT_EQ(parsed.counters.resyncs, 1u);
  EXPECT_TRUE(parsed.sentinel_intact);
}

TEST(FlockParser, ADroppedPhasingByteTurnsTheRestIntoGarbage) {
  std::vector<std::uint8_t> damaged = test_flock::record_bytes(sample_words(12));
  damaged.erase(damaged.begin());
  std::vector<std::uint8_t> bytes = damaged;
  append(bytes, test_flock::record_bytes(sample_words(16)));
  const Parsed parsed = parse(bytes, 1);
  ASSERT_EQ(parsed.records.size(), 1u);
  EXPECT_EQ(parsed.records[0].words[0], 16);
  EXPECT_EQ(parsed.counters.bytes_dropped, 11u);
  EXPECT_TRUE(parsed.sentinel_intact);
}

TEST(FlockParser, APhasingBitInsideARecordRestartsThere) {
  std::vector<std::uint8_t> bytes = test_flock::record_bytes(sample_words(8));
  bytes[6] |= 0x80;  // noise: bit 7 on a byte that must not have it
  append(bytes, test_flock::record_bytes(sample_words(20)));
  const Parsed parsed = parse(bytes, 1);
  ASSERT_EQ(parsed.records.size(), 1u) << "neither the cut record nor the fake one survives";
  EXPECT_EQ(parsed.records[0].words[0], 20);
  EXPECT_EQ(parsed.counters.bytes_dropped, 12u);  // 6 before the noise, 6 after it
  EXPECT_EQ(parsed.counters.resyncs, 2u);
  EXPECT_TRUE(parsed.sentinel_intact);
}

TEST(FlockParser, PositionMatrixRecordsAreTwentyFourBytes) {
  std::vector<std::int16_t> words(12, 0);
  words[0] = 400;
  words[3] = 32764;
  words[7] = 32764;
  words[11] = 32764;
  flock_driver::ParserConfig config;
  config.format = flock_driver::RecordFormat::position_matrix;
  const Parsed parsed = parse(test_flock::record_bytes(words), 1, 7, config);
  ASSERT_EQ(parsed.records.size(), 1u);
  EXPECT_EQ(parsed.records[0].word_count, 12u);
  EXPECT_EQ(parsed.records[0].words[11], 32764);
  EXPECT_TRUE(parsed.sentinel_intact);
}

TEST(FlockParser, GroupModeCarriesTheBirdAddress) {
  std::vector<std::uint8_t> bytes = test_flock::record_bytes(sample_words(4));
  bytes.push_back(3);
  flock_driver::ParserConfig config;
  config.group_mode = true;
  const Parsed parsed = parse(bytes, 1, 1000, config);
  ASSERT_EQ(parsed.records.size(), 1u);
  EXPECT_EQ(parsed.records[0].bird_address, 3);
}

TEST(FlockParser, StopsWhenTheOutputIsFullAndKeepsTheRestForLater) {
  std::vector<std::uint8_t> bytes;
  for (int i = 0; i < 3; ++i) {
    append(bytes, test_flock::record_bytes(sample_words(static_cast<std::int16_t>(i * 4))));
  }
  flock_driver::RecordParser parser;
  std::array<flock_driver::RawRecord, 2> out{};
  std::size_t consumed = 0;
  EXPECT_EQ(flock_driver::parse_bytes(parser, bytes, out, consumed), 2u);
  EXPECT_EQ(consumed, 24u);
  EXPECT_EQ(flock_driver::parse_bytes(parser, std::span(bytes).subspan(consumed), out, consumed),
            1u);
  EXPECT_EQ(out[0].words[0], 8);
}

TEST(FlockConversion, ScalesPositionByRangeAndAnglesToRadians) {
  flock_driver::RawRecord record;
  record.format = flock_driver::RecordFormat::position_angles;
  record.word_count = 6;
  record.words = {16384, -16384, 0, 16384, 0, -32768};
  flock_driver::ConversionConfig config;
  config.range_in = 72.0;
  const flock_driver::TrackerPose pose = flock_driver::to_pose(record, config);
  EXPECT_NEAR(pose.position_m[0], 36.0 * 0.0254, 1e-12);
  EXPECT_NEAR(pose.position_m[1], -36.0 * 0.0254, 1e-12);
  EXPECT_NEAR(pose.zyx_angles_rad[0], std::numbers::pi / 2, 1e-12);
  EXPECT_NEAR(pose.zyx_angles_rad[2], -std::numbers::pi, 1e-12);
  // Rz(90°) Rx(180°): x axis maps to y.
  EXPECT_NEAR(pose.rotation[3], 1.0, 1e-12);
  const hal::WristSample sample = flock_driver::to_wrist_sample(pose, 77);
  EXPECT_EQ(sample.time_ns, 77);
  EXPECT_EQ(sample.position_m, pose.position_m);
}

TEST(FlockConversion, MatrixRecordsGiveTheSameAnglesBack) {
  flock_driver::RawRecord angles;
  angles.format = flock_driver::RecordFormat::position_angles;
  angles.word_count = 6;
  angles.words = {0, 0, 0, 5000, -3000, 12000};
  const flock_driver::TrackerPose from_angles = flock_driver::to_pose(angles, {});
  flock_driver::RawRecord matrix;
  matrix.format = flock_driver::RecordFormat::position_matrix;
  matrix.word_count = 12;
  for (std::size_t i = 0; i < 9; ++i) {
    const std::size_t row = i % 3;
    const std::size_t column = i / 3;
    matrix.words[3 + i] =
        static_cast<std::int16_t>(std::lround(from_angles.rotation[row * 3 + column] * 32767.0));
  }
  const flock_driver::TrackerPose from_matrix = flock_driver::to_pose(matrix, {});
  for (std::size_t axis = 0; axis < 3; ++axis) {
    EXPECT_NEAR(from_matrix.zyx_angles_rad[axis], from_angles.zyx_angles_rad[axis], 1e-3);
  }
}

TEST(FlockConversion, OnlyTheThreeFlockRangesAreValid) {
  EXPECT_TRUE(flock_driver::is_valid_range_in(36));
  EXPECT_TRUE(flock_driver::is_valid_range_in(72));
  EXPECT_TRUE(flock_driver::is_valid_range_in(144));
  EXPECT_FALSE(flock_driver::is_valid_range_in(48));
}
