// Scaling from devices.md §D: inches = word * FS / 32768, degrees = word *
// 180 / 32768, matrix elements = word / 32768.
#include "drivers/flock/pose_conversion.hpp"

#include <cmath>
#include <numbers>

namespace drivers::flock {
namespace {

constexpr double kMetresPerInch = 0.0254;
constexpr double kWordScale = 32768.0;

std::array<double, 9> rotation_from_zyx(double z, double y, double x) noexcept {
  const double cz = std::cos(z), sz = std::sin(z);
  const double cy = std::cos(y), sy = std::sin(y);
  const double cx = std::cos(x), sx = std::sin(x);
  return {cz * cy,
          cz * sy * sx - sz * cx,
          cz * sy * cx + sz * sx,
          sz * cy,
          sz * sy * sx + cz * cx,
          sz * sy * cx - cz * sx,
          -sy,
          cy * sx,
          cy * cx};
}

std::array<double, 3> zyx_from_rotation(const std::array<double, 9>& r) noexcept {
  const double y = std::asin(std::fmax(-1.0, std::fmin(1.0, -r[6])));
  return {std::atan2(r[3], r[0]), y, std::atan2(r[7], r[8])};
}

}  // namespace

bool is_valid_range_in(double range_in) noexcept {
  return range_in == 36.0 || range_in == 72.0 || range_in == 144.0;
}

double position_m_from_word(std::int16_t word, double range_in) noexcept {
  return word * range_in / kWordScale * kMetresPerInch;
}

double angle_rad_from_word(std::int16_t word) noexcept {
  return word * std::numbers::pi / kWordScale;
}

TrackerPose to_pose(const RawRecord& record, const ConversionConfig& config) noexcept {
  TrackerPose pose;
  for (std::size_t axis = 0; axis < 3; ++axis) {
    pose.position_m[axis] = position_m_from_word(record.words[axis], config.range_in);
  }
  if (record.format == RecordFormat::position_angles) {
    for (std::size_t axis = 0; axis < 3; ++axis) {
      pose.zyx_angles_rad[axis] = angle_rad_from_word(record.words[3 + axis]);
    }
    pose.rotation =
        rotation_from_zyx(pose.zyx_angles_rad[0], pose.zyx_angles_rad[1], pose.zyx_angles_rad[2]);
    return pose;
  }
  for (std::size_t i = 0; i < 9; ++i) {
    const std::size_t row = config.matrix_words_column_major ? i % 3 : i / 3;
    const std::size_t column = config.matrix_words_column_major ? i / 3 : i % 3;
    pose.rotation[row * 3 + column] = record.words[3 + i] / kWordScale;
  }
  pose.zyx_angles_rad = zyx_from_rotation(pose.rotation);
  return pose;
}

hal::WristSample to_wrist_sample(const TrackerPose& pose, hal::TimeNs time_ns) noexcept {
  hal::WristSample sample;
  sample.time_ns = time_ns;
  sample.position_m = pose.position_m;
  sample.rotation = pose.rotation;
  sample.status = hal::WristSampleStatus::valid;
  return sample;
}

}  // namespace drivers::flock
