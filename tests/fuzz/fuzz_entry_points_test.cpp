// Runs the fuzz bodies under the normal compiler on a few thousand random
// inputs from a fixed seed (reproducible), plus inputs biased towards valid
// frames and records so the deep paths are reached without libFuzzer.
#include "fuzz_entry_points.hpp"

#include <gtest/gtest.h>

#include <random>
#include <vector>

namespace {

constexpr std::uint32_t kSeed = 20080610;  // fixed: a failure reproduces

std::vector<std::uint8_t> random_bytes(std::mt19937& rng, std::size_t max_size) {
  std::uniform_int_distribution<std::size_t> size_dist(0, max_size);
  std::uniform_int_distribution<int> byte_dist(0, 255);
  std::vector<std::uint8_t> bytes(size_dist(rng));
  for (auto& byte : bytes) {
    byte = static_cast<std::uint8_t>(byte_dist(rng));
  }
  return bytes;
}

}  // namespace

TEST(FuzzEntryPoints, FlockParserSurvivesRandomStreams) {
  std::mt19937 rng(kSeed);
  for (int i = 0; i < 3000; ++i) {
    std::vector<std::uint8_t> bytes = random_bytes(rng, 400);
    // Half the inputs: mostly bytes without the phasing bit, so records form.
    if (i % 2 == 0) {
      for (std::size_t b = 1; b < bytes.size(); ++b) {
        if (rng() % 13 != 0) {
          bytes[b] &= 0x7F;
        }
      }
    }
    ASSERT_EQ(hand_fuzz::flock_parser_one_input(bytes.data(), bytes.size()), 0);
  }
}

TEST(FuzzEntryPoints, BarrettFrameDecoderSurvivesRandomFrames) {
  std::mt19937 rng(kSeed + 1);
  for (int i = 0; i < 3000; ++i) {
    std::vector<std::uint8_t> bytes = random_bytes(rng, 11 * 40);
    // Half the inputs: hand-puck reply IDs and valid DLCs, so decoding succeeds.
    if (i % 2 == 0) {
      for (std::size_t f = 0; f + 11 <= bytes.size(); f += 11) {
        const std::uint32_t node = 11 + rng() % 4;
        const std::uint32_t group = (rng() % 2) != 0 ? 3 : 6;
        const std::uint32_t id = 0x400 | (node << 5) | group;
        bytes[f] = static_cast<std::uint8_t>(id & 0xFF);
        bytes[f + 1] = static_cast<std::uint8_t>(id >> 8);
        const std::uint8_t dlcs[] = {3, 4, 6, 8};
        bytes[f + 2] = dlcs[rng() % 4];
        bytes[f + 4] = (rng() % 4) != 0 ? 0 : bytes[f + 4];
        bytes[f + 3] |= group == 6 ? 0x80 : 0;
      }
    }
    ASSERT_EQ(hand_fuzz::barrett_frame_one_input(bytes.data(), bytes.size()), 0);
  }
}
