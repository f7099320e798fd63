// A convex narrow phase on libccd for the shape pairs Debian's ODE 0.16 has
// no collider for (it is built without libccd): cylinder against sphere,
// capsule and cylinder. Without it those pairs report no contact at all,
// so a URDF hand with cylinder links would pass through itself.
//
// convex_penetration() runs libccd's Minkowski Portal Refinement (MPR) on
// two shapes given by their support functions (spheres, capsules,
// cylinders, boxes, and point hulls: mesh-link hulls, triangles);
// register_convex_colliders() installs it as ODE's collider for those pairs
// and for mesh-link hulls (dConvex) against everything (hull_colliders.hpp)
// (dSetColliderOverride), so
// every dCollide and dSpaceCollide in the process (the collision world,
// the lift test) uses it. MPR allocates nothing (libccd's GJK/EPA
// penetration would: its polytope grows on the heap), and its iterations
// are bounded here, so a collision stays real-time safe.
//
// Contact conventions as ODE's own colliders: one contact per pair, the
// normal pointing into geom 1 (moving geom 1 along it by depth separates
// the two), the position MPR's (inside the overlap). The overlap verdict is
// MPR's, exact for convex shapes. MPR's own depth is along the direction
// its portal converged to, not the minimum one, so the depth and normal
// are refined: the depth reported is h(n) = n . support(n) of the
// Minkowski difference along the normal reported, minimised over n by a
// bounded local search from several starts. It is never shallower than the
// true penetration depth; on 106 random cylinder-sphere/capsule/cylinder
// overlaps (tests/models/convex_penetration_test, against a brute-force
// minimum over 40000 directions) 100 are exact to 0.02 mm and the rest up
// to 10 % deeper (h is not smooth at a cylinder's rim, where the search can
// stop short).
#pragma once

#include <cstdint>
#include <optional>
#include <span>

#include "planner/core/pose.hpp"

namespace planner::models {

struct ConvexShape {
  enum class Type { sphere, capsule, cylinder, box, hull };
  Type type = Type::sphere;
  Pose X_WorldShape = Pose::Identity();  // capsule and cylinder along local z
  double radius_m = 0.0;                 // sphere, capsule, cylinder
  double length_m = 0.0;                 // capsule (without caps), cylinder
  Vector3 box_size_m = Vector3::Zero();  // box: full edge lengths
  // hull: its vertices (shape frame; a triangle is a hull of 3), and a point
  // inside it (MPR starts from the shapes' interior points; a mesh link's
  // frame origin is often outside its mesh).
  std::span<const Vector3> points_Shape;
  Vector3 center_Shape = Vector3::Zero();
  // hull, optional: its edge graph (vertex i's neighbours are
  // neighbours[neighbour_begin[i] .. neighbour_begin[i + 1])), so the
  // support point is found by climbing from the last one instead of over
  // every vertex (a convex polytope's local maximum is global).
  std::span<const std::uint32_t> neighbour_begin;
  std::span<const std::uint32_t> neighbours;
  mutable std::uint32_t support_hint = 0;
};

struct ConvexContact {
  Vector3 position_m = Vector3::Zero();
  Vector3 normal = Vector3::UnitZ();  // into shape a: moving a along it separates
  double depth_m = 0.0;
};

// nullopt when the shapes do not overlap.
std::optional<ConvexContact> convex_penetration(const ConvexShape& a,
                                                const ConvexShape& b) noexcept;

// Installs the libccd colliders for cylinder-sphere, cylinder-capsule,
// cylinder-cylinder and dConvex (mesh hulls) against sphere, box, capsule,
// cylinder, dConvex and trimesh in ODE's collider table. Call with ODE initialised and
// no other thread inside ODE (OdeThreadScope does, when ODE's first scope
// in the process starts). Idempotent.
void register_convex_colliders() noexcept;

}  // namespace planner::models
