// Encodes Ascension Flock of Birds records (devices.md §D) from a sensor pose:
// POSITION/ANGLES (6 words, 12 bytes) and POSITION/MATRIX (12 words, 24
// bytes). Each 14-bit word is sent LS byte first, seven bits per byte; bit 7
// is set on the first byte of a record only (the phasing bit).
//
// Conventions: positions in the tracker frame, scaled by the full-scale range
// (36, 72 or 144 inches); angles are Z, Y, X (azimuth, elevation, roll) with
// R_TrackerSensor = Rz(azimuth) * Ry(elevation) * Rx(roll); the matrix words
// are R_TrackerSensor row by row, which is the Flock manual's matrix M
// (M = R^T) sent column by column as the manual lists it.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <span>

namespace sim {

enum class FlockRecordFormat : std::uint8_t { position_angles, position_matrix };

struct TrackerPose {
  std::array<double, 3> position_m{};
  std::array<double, 9> rotation{1, 0, 0, 0, 1, 0, 0, 0, 1};  // row-major R_TrackerSensor
};

constexpr double kMetresPerInch = 0.0254;
constexpr std::size_t kMaxFlockRecordBytes = 24;

constexpr std::size_t flock_record_bytes(FlockRecordFormat format) noexcept {
  return format == FlockRecordFormat::position_angles ? 12 : 24;
}

// Z, Y, X angles in radians of a rotation, and back.
std::array<double, 3> zyx_angles_from_rotation(const std::array<double, 9>& rotation) noexcept;
std::array<double, 9> rotation_from_zyx_angles(const std::array<double, 3>& zyx_rad) noexcept;

// Word values (before packing): saturated at the int16 range.
std::int16_t flock_position_word(double position_m, double range_in) noexcept;
std::int16_t flock_angle_word(double angle_rad) noexcept;  // wraps at ±180°
std::int16_t flock_matrix_word(double element) noexcept;

// Writes the record into out (at least flock_record_bytes(format) long) and
// returns the number of bytes written.
std::size_t encode_flock_record(FlockRecordFormat format, const TrackerPose& pose, double range_in,
                                std::span<std::uint8_t> out) noexcept;

}  // namespace sim
