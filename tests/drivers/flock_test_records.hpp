// Builds Flock of Birds record bytes the way the unit sends them, for tests.
#pragma once

#include <cstdint>
#include <vector>

namespace test_flock {

// One 14-bit-significant word as LS, MS bytes; phasing bit on the first byte.
inline void append_word(std::vector<std::uint8_t>& out, std::int16_t word, bool first) {
  const auto bits = static_cast<std::uint16_t>(word);
  auto ls = static_cast<std::uint8_t>((bits >> 2) & 0x7F);
  const auto ms = static_cast<std::uint8_t>((bits >> 9) & 0x7F);
  if (first) {
    ls = static_cast<std::uint8_t>(ls | 0x80);
  }
  out.push_back(ls);
  out.push_back(ms);
}

inline std::vector<std::uint8_t> record_bytes(const std::vector<std::int16_t>& words) {
  std::vector<std::uint8_t> out;
  for (std::size_t i = 0; i < words.size(); ++i) {
    append_word(out, words[i], i == 0);
  }
  return out;
}

// Words for a POSITION/ANGLES record, from inches and degrees.
inline std::vector<std::int16_t> position_angles_words(double x_in, double y_in, double z_in,
                                                       double z_deg, double y_deg, double x_deg,
                                                       double range_in) {
  const auto position = [range_in](double inches) {
    return static_cast<std::int16_t>(inches / range_in * 32768.0);
  };
  const auto angle = [](double degrees) {
    return static_cast<std::int16_t>(degrees / 180.0 * 32768.0);
  };
  return {position(x_in), position(y_in), position(z_in), angle(z_deg), angle(y_deg), angle(x_deg)};
}

}  // namespace test_flock
