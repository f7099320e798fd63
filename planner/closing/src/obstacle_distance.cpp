// Point-to-box and point-to-cylinder signed distances (see obstacle_distance.hpp).
#include "planner/closing/obstacle_distance.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace planner::closing {

namespace {

double box_signed_distance(const Vector3& half_size, const Vector3& p_Box) noexcept {
  const Vector3 q = p_Box.cwiseAbs() - half_size;
  const double outside = q.cwiseMax(0.0).norm();
  const double inside = std::min(q.maxCoeff(), 0.0);
  return outside + inside;
}

double cylinder_signed_distance(double radius_m, double half_height_m,
                                const Vector3& p_Cylinder) noexcept {
  const double radial = std::hypot(p_Cylinder.x(), p_Cylinder.y()) - radius_m;
  const double axial = std::abs(p_Cylinder.z()) - half_height_m;
  const double outside = std::hypot(std::max(radial, 0.0), std::max(axial, 0.0));
  const double inside = std::min(std::max(radial, axial), 0.0);
  return outside + inside;
}

}  // namespace

double obstacle_signed_distance(const models::Obstacle& obstacle,
                                const Vector3& p_Object) noexcept {
  const Vector3 p_Obstacle = obstacle.X_ObjectObstacle.inverse() * p_Object;
  if (obstacle.shape == models::Obstacle::Shape::box) {
    return box_signed_distance(0.5 * obstacle.box_size_m, p_Obstacle);
  }
  return cylinder_signed_distance(obstacle.radius_m, 0.5 * obstacle.height_m, p_Obstacle);
}

double obstacles_signed_distance(std::span<const models::Obstacle> obstacles,
                                 const Vector3& p_Object) noexcept {
  double nearest = std::numeric_limits<double>::infinity();
  for (const models::Obstacle& obstacle : obstacles) {
    nearest = std::min(nearest, obstacle_signed_distance(obstacle, p_Object));
  }
  return nearest;
}

}  // namespace planner::closing
