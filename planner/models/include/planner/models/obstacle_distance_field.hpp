// Exact signed distance from a point to an object's support obstacles
// (boxes, z-axis cylinders), which the object's mesh distance field does not
// cover. The stage-1 legality check, the closing forecast and the closing
// clearance grid all ask it. Built once per object (the obstacle-from-object
// transforms are inverted there); queries are const, noexcept,
// allocation-free and thread-safe.
#pragma once

#include <span>
#include <vector>

#include "planner/core/pose.hpp"
#include "planner/models/object_model.hpp"

namespace planner::models {

class ObstacleDistanceField {
 public:
  explicit ObstacleDistanceField(std::span<const Obstacle> obstacles);

  bool empty() const noexcept { return shapes_.empty(); }

  // Smallest signed distance (negative inside) over all obstacles of a point
  // in the object frame; +infinity when there are none. \note real-time safe.
  double signed_distance(const Vector3& p_Object) const noexcept;

  // Whether the point lies strictly inside some obstacle (signed distance
  // < 0); stops at the first one. \note real-time safe.
  bool contains(const Vector3& p_Object) const noexcept;

 private:
  struct Shape {
    Pose X_ObstacleObject;
    bool is_box = true;
    Vector3 half_size_m =
        Vector3::Zero();  // box: half edges; cylinder: (radius, radius, half height)
  };

  static double shape_signed_distance(const Shape& shape, const Vector3& p_Object) noexcept;

  std::vector<Shape> shapes_;
};

}  // namespace planner::models
