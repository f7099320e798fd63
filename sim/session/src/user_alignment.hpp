// What both scripted users (the steady one, scripted_user.cpp, and the
// human-like one, scripted_user_human.cpp) compute alike: durations in
// seconds, the angle between two rotations, and what the user aligns with
// the planned grasp. Internal to sim_session.
#pragma once

#include <Eigen/Geometry>

#include "hal/clock.hpp"
#include "planner/core/pose.hpp"

namespace sim::detail {

inline double seconds(hal::TimeNs duration_ns) {
  return static_cast<double>(duration_ns) * 1e-9;
}

inline double rotation_angle(const planner::Matrix3& a, const planner::Matrix3& b) {
  return Eigen::AngleAxisd(a.transpose() * b).angle();
}

// The user aligns the hand as seen (the controller's display of it when
// following the display, else the true wrist) with the planned grasp; the
// true wrist must then go to `grasp` (the planned pose moved by what
// separates the hand shown from the true one).
struct Alignment {
  planner::Pose seen_hand;
  planner::Pose grasp;
};

inline Alignment align_with_grasp(const planner::Pose& planned, const planner::Pose& true_hand,
                                  const planner::Pose* displayed_hand) {
  if (displayed_hand == nullptr) {
    return {true_hand, planned};
  }
  return {*displayed_hand, planner::Pose(true_hand * (displayed_hand->inverse() * planned))};
}

}  // namespace sim::detail
