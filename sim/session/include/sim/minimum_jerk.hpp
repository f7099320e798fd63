// Minimum-jerk motion (Flash & Hogan 1985), the smooth point-to-point path of
// a human reach: a quintic in time that ends at rest. The general form starts
// from a moving state, so a correction planned mid-reach (the scripted user's
// human reach, human_reach.hpp) joins the ongoing motion without a jump in
// position, velocity or acceleration.
#pragma once

#include <array>

#include "planner/core/pose.hpp"

namespace sim {

// The rest-to-rest profile over normalised time tau in [0, 1] (clamped):
// s(0) = 0, s(1) = 1, ds/dtau and d2s/dtau2 zero at both ends.
double minimum_jerk_progress(double tau) noexcept;
double minimum_jerk_rate(double tau) noexcept;          // ds/dtau
double minimum_jerk_acceleration(double tau) noexcept;  // d2s/dtau2

// One coordinate from (x0, v0, a0) at t = 0 to (x1, 0, 0) at duration_s: the
// quintic of least integrated squared jerk with those boundary conditions.
// Before 0 and after duration_s it holds its end values.
class MinimumJerkAxis {
 public:
  MinimumJerkAxis() = default;
  MinimumJerkAxis(double x0, double v0, double a0, double x1, double duration_s) noexcept;

  double position(double t_s) const noexcept;
  double velocity(double t_s) const noexcept;
  double acceleration(double t_s) const noexcept;
  double duration_s() const noexcept { return duration_s_; }

 private:
  std::array<double, 6> coefficients_{};  // of t^0 .. t^5
  double end_ = 0.0;                      // held exactly from duration_s on
  double duration_s_ = 0.0;
};

// Where a moving pose is and how it moves (object frame; angular rates as
// rotation-vector rates in the frame of the move's start orientation).
struct PoseMotion {
  planner::Pose X = planner::Pose::Identity();
  planner::Vector3 velocity_m_per_s = planner::Vector3::Zero();
  planner::Vector3 acceleration_m_per_s2 = planner::Vector3::Zero();
  planner::Vector3 angular_rate_rad_per_s = planner::Vector3::Zero();  // world (object) frame
  planner::Vector3 angular_acceleration_rad_per_s2 = planner::Vector3::Zero();
};

// A pose moved by minimum jerk from a moving start to a target at rest: the
// position per axis, the orientation as a rotation vector from the start
// orientation (exact at both ends). path_offset_m bends the path sideways:
// the offset times 4 s (1 - s) of the rest-to-rest profile, zero with zero
// rate at both ends (the small wander of a human path).
class MinimumJerkPoseMove {
 public:
  MinimumJerkPoseMove() = default;
  MinimumJerkPoseMove(const PoseMotion& start, const planner::Pose& target, double duration_s,
                      const planner::Vector3& path_offset_m = planner::Vector3::Zero()) noexcept;

  // t_s from the move's start.
  PoseMotion at(double t_s) const noexcept;
  double duration_s() const noexcept { return duration_s_; }
  const planner::Pose& target() const noexcept { return target_; }

 private:
  planner::Matrix3 R_start_ = planner::Matrix3::Identity();
  planner::Pose target_ = planner::Pose::Identity();
  std::array<MinimumJerkAxis, 3> position_;
  std::array<MinimumJerkAxis, 3>
      rotation_;  // rotation vector in the object frame, applied on the left
  planner::Vector3 path_offset_m_ = planner::Vector3::Zero();
  double duration_s_ = 0.0;
};

}  // namespace sim
