// How far a solution is from where the user's hand is now, ignoring motion
// along the approach axis (the user is expected to keep approaching):
// max(|angle| / (pi/4), lateral / 50 mm), the reference's distance measure
// (graspit-planner.md §1). 1.0 means 45 degrees or 50 mm off. The one
// implementation: the planner ranks with it, the firmware selects with it.
#pragma once

#include "planner/core/pose.hpp"

namespace planner::online {

inline constexpr double kApproachAngleScale_rad = 0.7853981633974483;  // pi/4
inline constexpr double kApproachLateralScale_m = 0.050;

// What counts as distance 1 (the firmware's interaction.* keys can change it).
struct ApproachDistanceScales {
  double angle_scale_rad = kApproachAngleScale_rad;
  double lateral_scale_m = kApproachLateralScale_m;
};

struct ApproachDistance {
  double value = 0.0;          // >= 0, the max above
  bool ahead = true;           // the solution lies ahead of the hand along the approach axis
  double angle_rad = 0.0;      // rotation between the two hand poses
  double lateral_m = 0.0;      // offset across the approach axis
  double translation_m = 0.0;  // full hand-to-solution distance
};

// X_ObjectHandNow: the user's hand; X_ObjectHandSolution: a grasp;
// approach_axis_Hand: unit approach direction in the hand frame (Barrett: +z).
// \note real-time safe
ApproachDistance distance_outside_approach(const Pose& X_ObjectHandNow,
                                           const Pose& X_ObjectHandSolution,
                                           const Vector3& approach_axis_Hand,
                                           const ApproachDistanceScales& scales = {}) noexcept;

}  // namespace planner::online
