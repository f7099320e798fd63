// Point-to-box and point-to-cylinder signed distances (see obstacle_distance_field.hpp).
#include "planner/models/obstacle_distance_field.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace planner::models {

namespace {

double box_signed_distance(const Vector3& half_size_m, const Vector3& p_Box) noexcept {
  const Vector3 q = p_Box.cwiseAbs() - half_size_m;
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

ObstacleDistanceField::ObstacleDistanceField(std::span<const Obstacle> obstacles) {
  shapes_.reserve(obstacles.size());
  for (const Obstacle& obstacle : obstacles) {
    const bool is_box = obstacle.shape == Obstacle::Shape::box;
    shapes_.push_back(
        {obstacle.X_ObjectObstacle.inverse(), is_box,
         is_box ? Vector3(0.5 * obstacle.box_size_m)
                : Vector3(obstacle.radius_m, obstacle.radius_m, 0.5 * obstacle.height_m)});
  }
}

double ObstacleDistanceField::shape_signed_distance(const Shape& shape,
                                                    const Vector3& p_Object) noexcept {
  const Vector3 p_Obstacle = shape.X_ObstacleObject * p_Object;
  return shape.is_box
             ? box_signed_distance(shape.half_size_m, p_Obstacle)
             : cylinder_signed_distance(shape.half_size_m.x(), shape.half_size_m.z(), p_Obstacle);
}

double ObstacleDistanceField::signed_distance(const Vector3& p_Object) const noexcept {
  double nearest = std::numeric_limits<double>::infinity();
  for (const Shape& shape : shapes_) {
    nearest = std::min(nearest, shape_signed_distance(shape, p_Object));
  }
  return nearest;
}

bool ObstacleDistanceField::contains(const Vector3& p_Object) const noexcept {
  // signed distance < 0 exactly when every per-axis excess (box) or both the
  // radial and the axial excess (cylinder) are < 0: the same terms as
  // shape_signed_distance, without its norms, and the cheap axial test of a
  // cylinder first (the closing forecast asks this for every box corner at
  // every step, mostly of points nowhere near the stand).
  return std::any_of(shapes_.begin(), shapes_.end(), [&p_Object](const Shape& shape) {
    const Vector3 p_Obstacle = shape.X_ObstacleObject * p_Object;
    if (shape.is_box) {
      return (p_Obstacle.cwiseAbs() - shape.half_size_m).maxCoeff() < 0.0;
    }
    return std::abs(p_Obstacle.z()) - shape.half_size_m.z() < 0.0 &&
           std::hypot(p_Obstacle.x(), p_Obstacle.y()) - shape.half_size_m.x() < 0.0;
  });
}

}  // namespace planner::models
