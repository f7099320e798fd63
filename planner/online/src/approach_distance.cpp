// distance_outside_approach (see approach_distance.hpp).
#include "planner/online/approach_distance.hpp"

#include <algorithm>
#include <cmath>

namespace planner::online {

ApproachDistance distance_outside_approach(const Pose& X_ObjectHandNow,
                                           const Pose& X_ObjectHandSolution,
                                           const Vector3& approach_axis_Hand,
                                           const ApproachDistanceScales& scales) noexcept {
  // The solution's pose seen from the current hand frame.
  const Pose X_NowSolution = X_ObjectHandNow.inverse() * X_ObjectHandSolution;
  const Vector3 p_NowSolution = X_NowSolution.translation();
  const double along_m = p_NowSolution.dot(approach_axis_Hand);
  const Eigen::AngleAxisd rotation(X_NowSolution.rotation());
  ApproachDistance distance;
  distance.angle_rad = std::abs(rotation.angle());
  distance.lateral_m = (p_NowSolution - along_m * approach_axis_Hand).norm();
  distance.translation_m = p_NowSolution.norm();
  distance.value = std::max(distance.angle_rad / scales.angle_scale_rad,
                            distance.lateral_m / scales.lateral_scale_m);
  distance.ahead = along_m >= 0.0;
  return distance;
}

}  // namespace planner::online
