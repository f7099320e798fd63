// Minimum-jerk profiles and moves; see the header.
#include "sim/minimum_jerk.hpp"

#include <Eigen/Geometry>
#include <algorithm>

namespace sim {

namespace {

double clamp01(double tau) noexcept {
  return std::clamp(tau, 0.0, 1.0);
}

planner::Vector3 rotation_vector(const planner::Matrix3& R) noexcept {
  const Eigen::AngleAxisd angle_axis(R);
  return angle_axis.angle() * angle_axis.axis();
}

planner::Matrix3 rotation_of(const planner::Vector3& rotation) noexcept {
  const double angle = rotation.norm();
  if (angle < 1e-15) {
    return planner::Matrix3::Identity();
  }
  return Eigen::AngleAxisd(angle, rotation / angle).toRotationMatrix();
}

}  // namespace

double minimum_jerk_progress(double tau) noexcept {
  const double t = clamp01(tau);
  return t * t * t * (10.0 + t * (-15.0 + 6.0 * t));
}

double minimum_jerk_rate(double tau) noexcept {
  const double t = clamp01(tau);
  return 30.0 * t * t * (1.0 - t) * (1.0 - t);
}

double minimum_jerk_acceleration(double tau) noexcept {
  const double t = clamp01(tau);
  return 60.0 * t * (1.0 - t) * (1.0 - 2.0 * t);
}

MinimumJerkAxis::MinimumJerkAxis(double x0, double v0, double a0, double x1,
                                 double duration_s) noexcept
    : end_(x1), duration_s_(std::max(duration_s, 1e-6)) {
  const double T = duration_s_;
  const double h = x1 - x0;
  coefficients_ = {x0,
                   v0,
                   0.5 * a0,
                   (20.0 * h - 12.0 * v0 * T - 3.0 * a0 * T * T) / (2.0 * T * T * T),
                   (-30.0 * h + 16.0 * v0 * T + 3.0 * a0 * T * T) / (2.0 * T * T * T * T),
                   (12.0 * h - 6.0 * v0 * T - a0 * T * T) / (2.0 * T * T * T * T * T)};
}

double MinimumJerkAxis::position(double t_s) const noexcept {
  if (t_s >= duration_s_) {
    return end_;
  }
  const double t = std::max(t_s, 0.0);
  const auto& c = coefficients_;
  return c[0] + t * (c[1] + t * (c[2] + t * (c[3] + t * (c[4] + t * c[5]))));
}

double MinimumJerkAxis::velocity(double t_s) const noexcept {
  if (t_s >= duration_s_) {
    return 0.0;
  }
  const double t = std::max(t_s, 0.0);
  const auto& c = coefficients_;
  return c[1] + t * (2.0 * c[2] + t * (3.0 * c[3] + t * (4.0 * c[4] + t * 5.0 * c[5])));
}

double MinimumJerkAxis::acceleration(double t_s) const noexcept {
  if (t_s >= duration_s_) {
    return 0.0;
  }
  const double t = std::max(t_s, 0.0);
  const auto& c = coefficients_;
  return 2.0 * c[2] + t * (6.0 * c[3] + t * (12.0 * c[4] + t * 20.0 * c[5]));
}

MinimumJerkPoseMove::MinimumJerkPoseMove(const PoseMotion& start, const planner::Pose& target,
                                         double duration_s,
                                         const planner::Vector3& path_offset_m) noexcept
    : R_start_(start.X.linear()),
      target_(target),
      path_offset_m_(path_offset_m),
      duration_s_(std::max(duration_s, 1e-6)) {
  const planner::Vector3 rotation_to_target =
      rotation_vector(target.linear() * R_start_.transpose());
  for (Eigen::Index axis = 0; axis < 3; ++axis) {
    const auto i = static_cast<std::size_t>(axis);
    position_[i] =
        MinimumJerkAxis(start.X.translation()[axis], start.velocity_m_per_s[axis],
                        start.acceleration_m_per_s2[axis], target.translation()[axis], duration_s_);
    rotation_[i] = MinimumJerkAxis(0.0, start.angular_rate_rad_per_s[axis],
                                   start.angular_acceleration_rad_per_s2[axis],
                                   rotation_to_target[axis], duration_s_);
  }
}

PoseMotion MinimumJerkPoseMove::at(double t_s) const noexcept {
  const double tau = t_s / duration_s_;
  // The bend 4 s (1 - s) and its time derivatives.
  const double s = minimum_jerk_progress(tau);
  const double ds = minimum_jerk_rate(tau) / duration_s_;
  const double dds = minimum_jerk_acceleration(tau) / (duration_s_ * duration_s_);
  const double bend = 4.0 * s * (1.0 - s);
  const double bend_rate = 4.0 * (1.0 - 2.0 * s) * ds;
  const double bend_acceleration = 4.0 * ((1.0 - 2.0 * s) * dds - 2.0 * ds * ds);
  PoseMotion motion;
  planner::Vector3 rotation;
  for (Eigen::Index axis = 0; axis < 3; ++axis) {
    const auto i = static_cast<std::size_t>(axis);
    motion.X.translation()[axis] = position_[i].position(t_s) + bend * path_offset_m_[axis];
    motion.velocity_m_per_s[axis] = position_[i].velocity(t_s) + bend_rate * path_offset_m_[axis];
    motion.acceleration_m_per_s2[axis] =
        position_[i].acceleration(t_s) + bend_acceleration * path_offset_m_[axis];
    rotation[axis] = rotation_[i].position(t_s);
    motion.angular_rate_rad_per_s[axis] = rotation_[i].velocity(t_s);
    motion.angular_acceleration_rad_per_s2[axis] = rotation_[i].acceleration(t_s);
  }
  if (t_s >= duration_s_) {
    motion.X = target_;  // exactly, not through the rotation vector
  } else {
    motion.X.linear() = rotation_of(rotation) * R_start_;
  }
  return motion;
}

}  // namespace sim
