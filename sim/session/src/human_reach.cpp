// The human reach's draws and sub-movements; see the header.
#include "sim/human_reach.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <numbers>

namespace sim {

HumanReach::HumanReach(const HumanReachBehaviour& behaviour,
                       const planner::Vector3& world_up_Object, std::uint64_t seed)
    : behaviour_(behaviour), up_Object_(world_up_Object.normalized()), random_(seed) {}

double HumanReach::uniform(double low, double high) noexcept {
  // Not std::uniform_real_distribution: its output is not specified across
  // standard libraries; this is (53 random bits).
  const double unit = static_cast<double>(random_() >> 11) * 0x1.0p-53;
  return low + (high - low) * unit;
}

planner::Vector3 HumanReach::draw_direction() noexcept {
  // Uniform over the cap: the height above the table's plane (the sine of
  // the elevation) is uniform on the sphere.
  const double height = uniform(std::sin(behaviour_.min_elevation_rad), 1.0);
  const double azimuth = uniform(0.0, 2.0 * std::numbers::pi);
  planner::Vector3 side = up_Object_.unitOrthogonal();
  const planner::Vector3 other = up_Object_.cross(side);
  const double across = std::sqrt(std::max(0.0, 1.0 - height * height));
  return (height * up_Object_ + across * (std::cos(azimuth) * side + std::sin(azimuth) * other))
      .normalized();
}

double HumanReach::duration_s(double distance_m, double angle_rad) const noexcept {
  const double by_position = std::log2(1.0 + distance_m / behaviour_.fitts_width_m);
  const double by_angle = std::log2(1.0 + angle_rad / behaviour_.fitts_width_rad);
  return behaviour_.fitts_intercept_s + behaviour_.fitts_slope_s * std::max(by_position, by_angle);
}

void HumanReach::rest_at(const planner::Pose& X_ObjectHand, double now_s) noexcept {
  PoseMotion still;
  still.X = X_ObjectHand;
  move_ = MinimumJerkPoseMove(still, X_ObjectHand, 1e-6);
  move_start_s_ = now_s;
  aim_ = X_ObjectHand;
}

void HumanReach::move_to(const planner::Pose& aim, double now_s, bool noisy,
                         double min_duration_s) noexcept {
  const PoseMotion from = motion(now_s);
  const planner::Vector3 delta = aim.translation() - from.X.translation();
  const double distance_m = delta.norm();
  const double angle_rad = Eigen::AngleAxisd(from.X.linear().transpose() * aim.linear()).angle();
  planner::Pose target = aim;
  planner::Vector3 bend_m = planner::Vector3::Zero();
  if (noisy) {
    const double position_sd_m = behaviour_.endpoint_noise * distance_m;
    target.translation() += position_sd_m * planner::Vector3(normal(), normal(), normal());
    // Per axis, so the angle's error has about endpoint_noise * angle as
    // its standard deviation.
    const double angle_sd_rad = behaviour_.endpoint_noise * angle_rad / std::sqrt(3.0);
    const planner::Vector3 turn = angle_sd_rad * planner::Vector3(normal(), normal(), normal());
    if (turn.norm() > 0.0) {
      target.linear() =
          Eigen::AngleAxisd(turn.norm(), turn.normalized()).toRotationMatrix() * aim.linear();
    }
    if (distance_m > 1e-9) {
      // A sideways bend: any direction perpendicular to the move.
      planner::Vector3 across(normal(), normal(), normal());
      const planner::Vector3 along = delta / distance_m;
      across -= across.dot(along) * along;
      bend_m = behaviour_.path_noise * distance_m * across / std::sqrt(2.0);
    }
  }
  move_ = MinimumJerkPoseMove(from, target,
                              std::max(min_duration_s, duration_s(distance_m, angle_rad)), bend_m);
  move_start_s_ = now_s;
  aim_ = aim;
  ++moves_;
}

}  // namespace sim
