// A small test-side Flock of Birds record decoder, written from devices.md §D
// apart from drivers/flock, to check the tracker simulator's bytes.
#pragma once

#include <array>
#include <cstdint>
#include <numbers>
#include <span>

namespace sim_test {

inline std::int16_t flock_word(std::uint8_t ls, std::uint8_t ms) {
  return static_cast<std::int16_t>(static_cast<std::uint16_t>((ms << 9) | ((ls & 0x7F) << 2)));
}

struct DecodedFlockRecord {
  std::array<double, 3> position_in{};
  std::array<double, 3> zyx_deg{};  // POSITION/ANGLES
  std::array<double, 9> matrix{};   // POSITION/MATRIX, as sent
};

inline DecodedFlockRecord decode_flock_record(std::span<const std::uint8_t> bytes,
                                              double range_in) {
  DecodedFlockRecord record;
  const auto word = [&](std::size_t i) { return flock_word(bytes[2 * i], bytes[2 * i + 1]); };
  for (std::size_t i = 0; i < 3; ++i) {
    record.position_in[i] = word(i) * range_in / 32768.0;
  }
  if (bytes.size() == 12) {
    for (std::size_t i = 0; i < 3; ++i) {
      record.zyx_deg[i] = word(3 + i) * 180.0 / 32768.0;
    }
  } else {
    for (std::size_t i = 0; i < 9; ++i) {
      record.matrix[i] = word(3 + i) / 32768.0;
    }
  }
  return record;
}

}  // namespace sim_test
