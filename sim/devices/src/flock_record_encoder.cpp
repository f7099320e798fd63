// Flock of Birds record encoding; conventions in the header.
#include "sim/flock_record_encoder.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace sim {

namespace {

std::int16_t saturate_word(double scaled) noexcept {
  return static_cast<std::int16_t>(std::clamp(std::lround(scaled), -32768L, 32767L));
}

void put_word(std::int16_t word, std::uint8_t* out) noexcept {
  // 14 significant bits: bits 8..2 go in the LS byte, bits 15..9 in the MS byte.
  const auto bits = static_cast<std::uint16_t>(word);
  out[0] = static_cast<std::uint8_t>((bits >> 2) & 0x7Fu);
  out[1] = static_cast<std::uint8_t>((bits >> 9) & 0x7Fu);
}

}  // namespace

std::array<double, 3> zyx_angles_from_rotation(const std::array<double, 9>& r) noexcept {
  const double azimuth = std::atan2(r[3], r[0]);
  const double elevation = std::atan2(-r[6], std::hypot(r[0], r[3]));
  const double roll = std::atan2(r[7], r[8]);
  return {azimuth, elevation, roll};
}

std::array<double, 9> rotation_from_zyx_angles(const std::array<double, 3>& zyx_rad) noexcept {
  const double ca = std::cos(zyx_rad[0]), sa = std::sin(zyx_rad[0]);
  const double ce = std::cos(zyx_rad[1]), se = std::sin(zyx_rad[1]);
  const double cr = std::cos(zyx_rad[2]), sr = std::sin(zyx_rad[2]);
  return {ca * ce,
          ca * se * sr - sa * cr,
          ca * se * cr + sa * sr,
          sa * ce,
          sa * se * sr + ca * cr,
          sa * se * cr - ca * sr,
          -se,
          ce * sr,
          ce * cr};
}

std::int16_t flock_position_word(double position_m, double range_in) noexcept {
  return saturate_word(position_m / kMetresPerInch / range_in * 32768.0);
}

std::int16_t flock_angle_word(double angle_rad) noexcept {
  long word = std::lround(angle_rad / std::numbers::pi * 32768.0);
  // ±180° is one direction; the word range ends at -32768.
  word = ((word + 32768L) % 65536L + 65536L) % 65536L - 32768L;
  return static_cast<std::int16_t>(word);
}

std::int16_t flock_matrix_word(double element) noexcept {
  return saturate_word(element * 32768.0);
}

std::size_t encode_flock_record(FlockRecordFormat format, const TrackerPose& pose, double range_in,
                                std::span<std::uint8_t> out) noexcept {
  const std::size_t size = flock_record_bytes(format);
  if (out.size() < size) {
    return 0;
  }
  std::size_t word_index = 0;
  const auto emit = [&](std::int16_t word) {
    put_word(word, &out[2 * word_index]);
    ++word_index;
  };
  for (double coordinate : pose.position_m) {
    emit(flock_position_word(coordinate, range_in));
  }
  if (format == FlockRecordFormat::position_angles) {
    for (double angle : zyx_angles_from_rotation(pose.rotation)) {
      emit(flock_angle_word(angle));
    }
  } else {
    for (double element : pose.rotation) {
      emit(flock_matrix_word(element));
    }
  }
  out[0] |= 0x80u;  // phasing bit
  return size;
}

}  // namespace sim
