// Exact signed distance from a point to the object's support obstacles
// (boxes, z-axis cylinders), which the object's distance field does not cover.
#pragma once

#include <span>

#include "planner/core/pose.hpp"
#include "planner/models/object_model.hpp"

namespace planner::closing {

// Negative inside. p_Object in the object frame.
double obstacle_signed_distance(const models::Obstacle& obstacle, const Vector3& p_Object) noexcept;

// Smallest over all obstacles; +infinity when there are none.
double obstacles_signed_distance(std::span<const models::Obstacle> obstacles,
                                 const Vector3& p_Object) noexcept;

}  // namespace planner::closing
