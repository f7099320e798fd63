// Internal to planner_models: the pieces of the libccd narrow phase that
// the cylinder colliders (convex_penetration.cpp) and the mesh-hull
// colliders (hull_colliders.cpp) share. All allocation-free.
#pragma once

#include <ode/ode.h>

#include <optional>

#include "planner/models/convex_penetration.hpp"

namespace planner::models {

// A placeable geom's pose (ODE keeps rotations row-major, 3x4).
inline Pose pose_of_geom(dGeomID geom) noexcept {
  const dReal* position = dGeomGetPosition(geom);
  const dReal* rotation = dGeomGetRotation(geom);
  Pose X = Pose::Identity();
  for (int row = 0; row < 3; ++row) {
    for (int col = 0; col < 3; ++col) {
      X.linear()(row, col) = rotation[4 * row + col];
    }
    X.translation()[row] = position[row];
  }
  return X;
}

// The point of `shape` farthest along `direction` (world frame).
Vector3 support_point(const ConvexShape& shape, const Vector3& direction_World) noexcept;

// The support point of the Minkowski difference a - b along n.
Vector3 difference_support(const ConvexShape& a, const ConvexShape& b, const Vector3& n) noexcept;

// h(n): how far b must move along unit `separating` to clear a.
double penetration_along(const ConvexShape& a, const ConvexShape& b,
                         const Vector3& separating) noexcept;

// Compass search on the unit sphere for the minimum of h from n (bounded).
void refine_direction(const ConvexShape& a, const ConvexShape& b, Vector3& n,
                      double& depth) noexcept;

// libccd's MPR as it is: moving b along `separating` by depth_m separates
// the two (depth along MPR's own direction, not the minimum one).
struct MprPenetration {
  Vector3 position_m = Vector3::Zero();
  Vector3 separating = Vector3::UnitZ();
  double depth_m = 0.0;
};
std::optional<MprPenetration> mpr_penetration(const ConvexShape& a, const ConvexShape& b) noexcept;

// The shape of an ODE sphere, capsule, cylinder, box or mesh hull (dConvex
// made by HullGeom); false for any other geom.
bool shape_of_geom(dGeomID geom, ConvexShape& shape) noexcept;

// The world box of `geom` (its shape from shape_of_geom): a mesh hull's
// own, from six support points (tighter than ODE's AABB of its bounding
// box), else ODE's AABB.
void tight_world_bounds(dGeomID geom, const ConvexShape& shape, Vector3& low,
                        Vector3& high) noexcept;

// Keeps a mesh hull's support hint for its next collide.
void keep_support_hint(dGeomID geom, const ConvexShape& shape) noexcept;

// One ODE contact from ours (normal into o1).
void write_contact(const ConvexContact& found, dGeomID o1, dGeomID o2,
                   dContactGeom* contact) noexcept;

// ODE collider: mesh hull (o1, dConvex) against a trimesh (o2).
int hull_trimesh_collider(dGeomID o1, dGeomID o2, int flags, dContactGeom* contacts, int skip);

}  // namespace planner::models
