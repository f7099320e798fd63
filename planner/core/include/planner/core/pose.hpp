// The one frame convention of the project (DESIGN.md §2).
//
// X_AB is the pose of frame B expressed in frame A: a point p_B in B maps to
// p_A = X_AB * p_B, and poses compose as X_AC = X_AB * X_BC. Units are metres
// and radians. Rotations are proper (det +1); translations in metres.
#pragma once

#include <Eigen/Geometry>
#include <array>

namespace planner {

using Pose = Eigen::Isometry3d;
using Vector3 = Eigen::Vector3d;
using Matrix3 = Eigen::Matrix3d;

// Row-major 4x4 of a pose, the layout of every JSON report.
std::array<double, 16> to_row_major(const Pose& X_AB);

// Inverse of to_row_major; the bottom row is ignored, the rotation is used as given.
Pose from_row_major(const std::array<double, 16>& values);

}  // namespace planner
