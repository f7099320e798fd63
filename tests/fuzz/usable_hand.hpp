// The property every fuzzed hand loader shares: a hand it accepts is one the
// planner can use, its DOF limits finite and in order, and its forward
// kinematics finite at the lower limits, the middle and the upper limits.
#pragma once

#include <cmath>
#include <vector>

#include "fuzz_support.hpp"
#include "planner/models/hand_model.hpp"

namespace hand_fuzz {

inline void check_usable_hand(const planner::models::HandModel& hand) {
  for (const planner::models::Dof& dof : hand.dofs()) {
    check(std::isfinite(dof.lower) && std::isfinite(dof.upper) && dof.lower <= dof.upper);
  }
  std::vector<planner::Pose> X_HandLink(hand.link_count());
  for (const double fraction : {0.0, 0.5, 1.0}) {
    std::vector<double> dofs;
    for (const planner::models::Dof& dof : hand.dofs()) {
      dofs.push_back(dof.lower + fraction * (dof.upper - dof.lower));
    }
    if (hand.forward_kinematics(dofs, planner::Pose::Identity(), X_HandLink)) {
      for (const planner::Pose& pose : X_HandLink) {
        check(pose.matrix().allFinite());
      }
    }
  }
}

}  // namespace hand_fuzz
