// distance_outside_approach (see approach_distance.hpp).
#include "planner/online/approach_distance.hpp"

#include <algorithm>
#include <cmath>

namespace planner::online {

ApproachDistance distance_outside_approach(const Pose& X_ObjectHandNow,
                                           const Pose& X_ObjectHandSolution,
                                           const Vector3& approach_axis_Hand) noexcept {
  // The solution's pose seen from the current hand frame.
  const Pose X_NowSolution = X_ObjectHandNow.inverse() * X_ObjectHandSolution;
  const Vector3 p_NowSolution = X_NowSolution.translation();
  const double along_m = p_NowSolution.dot(approach_axis_Hand);
  const double lateral_m = (p_NowSolution - along_m * approach_axis_Hand).norm();
  const Eigen::AngleAxisd rotation(X_NowSolution.rotation());
  const double angle_rad = std::abs(rotation.angle());
  ApproachDistance distance;
  distance.value =
      std::max(angle_rad / kApproachAngleScale_rad, lateral_m / kApproachLateralScale_m);
  distance.ahead = along_m >= 0.0;
  return distance;
}

}  // namespace planner::online
