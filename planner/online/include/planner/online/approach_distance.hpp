// How far a solution is from where the user's hand is now, ignoring motion
// along the approach axis (the user is expected to keep approaching):
// max(|angle| / (pi/4), lateral / 50 mm), the reference's distance measure
// (graspit-planner.md §1). 1.0 means 45 degrees or 50 mm off.
#pragma once

#include "planner/core/pose.hpp"

namespace planner::online {

inline constexpr double kApproachAngleScale_rad = 0.7853981633974483;  // pi/4
inline constexpr double kApproachLateralScale_m = 0.050;

struct ApproachDistance {
  double value = 0.0;  // >= 0, the max above
  bool ahead = true;   // the solution lies ahead of the hand along the approach axis
};

// X_ObjectHandNow: the user's hand; X_ObjectHandSolution: a grasp;
// approach_axis_Hand: unit approach direction in the hand frame (Barrett: +z).
ApproachDistance distance_outside_approach(const Pose& X_ObjectHandNow,
                                           const Pose& X_ObjectHandSolution,
                                           const Vector3& approach_axis_Hand) noexcept;

}  // namespace planner::online
