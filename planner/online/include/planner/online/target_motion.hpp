// When a new wrist target counts as a new approach rather than tracker
// noise: the planner's restart timer and stage 1's memory of what it already
// sent start over only then (a retarget arrives every slice while the user
// holds still, so an exact comparison would reset them every 0.2 s).
#pragma once

#include <Eigen/Geometry>
#include <algorithm>

#include "planner/core/pose.hpp"

namespace planner::online {

// 5 mm and 9 deg: the novelty distance of AnnealingSearchOptions (0.025 of
// the candidate buffer's 0.2 m and 2 pi scales).
inline constexpr double kNewApproachTranslation_m = 0.005;
inline constexpr double kNewApproachRotation_rad = 0.157;

// The thresholds for a wrist pose known to within position_sigma_m and
// angle_sigma_rad (the controller's wrist filter, per axis): three standard
// deviations at least, so a noisy tracker's jitter is not a new approach.
struct NewApproachThresholds {
  double translation_m = kNewApproachTranslation_m;
  double rotation_rad = kNewApproachRotation_rad;
};

inline NewApproachThresholds new_approach_thresholds(double position_sigma_m,
                                                     double angle_sigma_rad) noexcept {
  return {std::max(kNewApproachTranslation_m, 3.0 * position_sigma_m),
          std::max(kNewApproachRotation_rad, 3.0 * angle_sigma_rad)};
}

inline bool moved_beyond(const Pose& before, const Pose& after, double translation_m,
                         double rotation_rad) noexcept {
  const Pose X_BeforeAfter = before.inverse() * after;
  return X_BeforeAfter.translation().norm() > translation_m ||
         Eigen::AngleAxisd(Matrix3(X_BeforeAfter.linear())).angle() > rotation_rad;
}

}  // namespace planner::online
