// Flock record words -> SI pose (metres, radians, rotation matrix). Inches and
// degrees end here.
#pragma once

#include <array>

#include "drivers/flock/record_parser.hpp"
#include "hal/wrist_sample.hpp"

namespace drivers::flock {

struct ConversionConfig {
  // Full-scale position range: 36 or 72 inches (standard transmitter) or
  // 144 (extended-range transmitter). devices.md open question 5.
  double range_in = 36.0;
  // Order of the nine MATRIX words. The Flock manual sends the matrix column
  // by column; devices.md does not say, so it is a setting to verify.
  bool matrix_words_column_major = true;
};

bool is_valid_range_in(double range_in) noexcept;

struct TrackerPose {
  std::array<double, 3> position_m{};
  // Flock order: rotation about Z (azimuth), Y (elevation), X (roll).
  std::array<double, 3> zyx_angles_rad{};
  std::array<double, 9> rotation{1, 0, 0, 0, 1, 0, 0, 0, 1};  // row-major, sensor in tracker
};

// Angles records build rotation = Rz(z) Ry(y) Rx(x); matrix records give the
// angles back by the same Z-Y-X decomposition.
TrackerPose to_pose(const RawRecord& record, const ConversionConfig& config) noexcept;

hal::WristSample to_wrist_sample(const TrackerPose& pose, hal::TimeNs time_ns) noexcept;

// One position word in metres and one angle word in radians (the quantum is
// range_in * 0.0254 / 8192 m and pi / 8192 rad, 14 significant bits).
double position_m_from_word(std::int16_t word, double range_in) noexcept;
double angle_rad_from_word(std::int16_t word) noexcept;

}  // namespace drivers::flock
