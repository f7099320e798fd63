// Random hand postures for the collision tests and benchmarks: DOFs drawn
// uniformly within their limits and a uniformly random rotation. The
// distributions are passed in (a normal distribution keeps a cached value),
// so callers keep the random streams they had.
#pragma once

#include <Eigen/Geometry>
#include <random>
#include <span>

#include "planner/core/pose.hpp"
#include "planner/models/hand_model.hpp"

namespace test_support {

// One uniform draw per DOF, in DOF order.
template <typename Random>
void random_dofs(const planner::models::HandModel& hand, Random& random,
                 std::uniform_real_distribution<double>& unit, std::span<double> dofs) {
  for (std::size_t d = 0; d < dofs.size(); ++d) {
    const planner::models::Dof& dof = hand.dofs()[d];
    dofs[d] = dof.lower + unit(random) * (dof.upper - dof.lower);
  }
}

// A normalised Gaussian quaternion: uniform over rotations.
template <typename Random>
planner::Matrix3 random_rotation(Random& random, std::normal_distribution<double>& normal) {
  return Eigen::Quaterniond(normal(random), normal(random), normal(random), normal(random))
      .normalized()
      .toRotationMatrix();
}

}  // namespace test_support
