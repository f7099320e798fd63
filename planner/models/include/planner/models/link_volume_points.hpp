// Points through the volume of every collision shape of a placed hand, on a
// grid of a given spacing (boxes, spheres, cylinders, capsules; mesh shapes
// through their vertices), for checks that measure a posture by sampling
// rather than by a collider: the bench's containment check and the tests'
// analytic oracles. Shapes a caller says are too far away are skipped whole.
#pragma once

#include <algorithm>
#include <cmath>
#include <span>

#include "planner/core/pose.hpp"
#include "planner/models/hand_model.hpp"

namespace planner::models {

// Radius of a sphere about the shape frame's origin holding the shape.
inline double shape_bounding_radius_m(const CollisionShape& shape) {
  switch (shape.type) {
    case CollisionShape::Type::box:
      return 0.5 * shape.box_size_m.norm();
    case CollisionShape::Type::sphere:
      return shape.radius_m;
    case CollisionShape::Type::cylinder:
      return std::hypot(shape.radius_m, 0.5 * shape.length_m);
    case CollisionShape::Type::capsule:
      return shape.radius_m + 0.5 * shape.length_m;
    case CollisionShape::Type::mesh: {
      double r = 0.0;
      if (shape.mesh) {
        for (const Vector3& v : shape.mesh->vertices_m)
          r = std::max(r, v.norm());
      }
      return r;
    }
  }
  return 0.0;
}

// Calls visit(link, p_Object) for every grid point of every shape for which
// wanted(X_ObjectShape, bounding_radius_m) is true. The grid includes each
// box's corners and faces (spacing at most spacing_m along each edge).
template <typename Wanted, typename Visit>
void for_each_link_volume_point(const HandModel& hand, std::span<const Pose> X_ObjectLink,
                                double spacing_m, Wanted&& wanted, Visit&& visit) {
  for (std::size_t l = 0; l < hand.link_count(); ++l) {
    const int link = static_cast<int>(l);
    for (const CollisionShape& shape : hand.links()[l].shapes) {
      const Pose X_ObjectShape = X_ObjectLink[l] * shape.X_LinkShape;
      if (!wanted(X_ObjectShape, shape_bounding_radius_m(shape))) {
        continue;
      }
      if (shape.type == CollisionShape::Type::mesh) {
        if (shape.mesh) {
          for (const Vector3& v : shape.mesh->vertices_m)
            visit(link, X_ObjectShape * v);
        }
        continue;
      }
      Vector3 half = Vector3::Zero();
      switch (shape.type) {
        case CollisionShape::Type::box:
          half = 0.5 * shape.box_size_m;
          break;
        case CollisionShape::Type::sphere:
          half = Vector3::Constant(shape.radius_m);
          break;
        case CollisionShape::Type::cylinder:
          half = Vector3(shape.radius_m, shape.radius_m, 0.5 * shape.length_m);
          break;
        case CollisionShape::Type::capsule:
          half = Vector3(shape.radius_m, shape.radius_m, 0.5 * shape.length_m + shape.radius_m);
          break;
        case CollisionShape::Type::mesh:
          break;
      }
      const auto inside_shape = [&](const Vector3& q) {
        switch (shape.type) {
          case CollisionShape::Type::box:
            return true;
          case CollisionShape::Type::sphere:
            return q.norm() <= shape.radius_m;
          case CollisionShape::Type::cylinder:
            return std::hypot(q.x(), q.y()) <= shape.radius_m;
          case CollisionShape::Type::capsule: {
            const double z = std::clamp(q.z(), -0.5 * shape.length_m, 0.5 * shape.length_m);
            return (q - Vector3(0.0, 0.0, z)).norm() <= shape.radius_m;
          }
          case CollisionShape::Type::mesh:
            break;
        }
        return false;
      };
      int n[3];
      for (int axis = 0; axis < 3; ++axis) {
        n[axis] = std::max(1, static_cast<int>(std::ceil(2.0 * half[axis] / spacing_m))) + 1;
      }
      const auto at = [&](int axis, int index) {
        return -half[axis] + 2.0 * half[axis] * index / (n[axis] - 1);
      };
      for (int i = 0; i < n[0]; ++i) {
        for (int j = 0; j < n[1]; ++j) {
          for (int k = 0; k < n[2]; ++k) {
            const Vector3 q(at(0, i), at(1, j), at(2, k));
            if (inside_shape(q)) {
              visit(link, X_ObjectShape * q);
            }
          }
        }
      }
    }
  }
}

}  // namespace planner::models
