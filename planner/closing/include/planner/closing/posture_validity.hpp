// The volumetric validity check of a closed posture: how deep the deepest
// point of any link's collision volume lies inside the object or an
// obstacle. Independent of the ODE colliders that produced the posture
// (their box-trimesh depth is meaningless for deep overlaps, and a shape
// wholly inside a trimesh meets no triangle, so it is not reported at all):
// it measures the exact signed-distance field (closest triangles, pseudo-
// normal sign) and the obstacles' analytic distances instead.
//
// Method: branch and bound over each shape's volume. A cell (box) of the
// shape with centre c and circumradius r holds no point deeper than
// -d(c) + r (the signed distance is 1-Lipschitz), so a cell that cannot beat
// the deepest point found so far is dropped and the rest are split in eight,
// down to cells of resolution_m. The answer is exact to within
// resolution_m; a posture far from the surface costs one lookup per shape.
// Hand-written: no library offers a volumetric penetration query on a
// distance field, and this one is bounded and allocation-free.
#pragma once

#include <cstddef>
#include <limits>
#include <span>
#include <vector>

#include "planner/closing/clearance_field.hpp"
#include "planner/core/pose.hpp"
#include "planner/models/hand_model.hpp"

namespace planner::closing {

struct LinkPenetration {
  double depth_m = 0.0;  // >= 0: deepest link point inside anything, 0 if none
  int link = -1;         // the link holding it, -1 if none
  std::size_t lookups = 0;
  std::size_t confirmations = 0;  // brute-force re-measurements
  bool capped = false;            // the lookup cap stopped the search (then depth is a lower bound)
};

class PostureValidity {
 public:
  // `field` supplies the exact object + obstacle distance and must outlive
  // this object. Mesh shapes are checked at their vertices only (a convex
  // piece inside a thin part between vertices is missed: documented).
  //
  // With `confirm_mesh` (the object's mesh, outliving this object), a point
  // the field puts deeper than confirm_above_m is measured again by brute
  // force (closest triangle, winding-number sign: mesh_distance.hpp), at
  // most max_confirmations per call: the field's closest-triangle cache can
  // pick the far face of a wall thinner than its cell (the glass's 2.5 mm
  // wall: a fingertip touching it read 0.76 mm deep, 0.05 mm by
  // containment), which would reject a valid grasp.
  PostureValidity(const models::HandModel& hand, const ClearanceField& field,
                  double resolution_m = 2.5e-4, std::size_t max_lookups = 200'000,
                  const models::TriangleMesh* confirm_mesh = nullptr, double confirm_above_m = 5e-4,
                  std::size_t max_confirmations = 32);

  // Deepest penetration over every link at these poses (object frame).
  // Stops as soon as a point deeper than stop_above_m is found (a check
  // against a limit needs no more; a flat face sunk into a plate is a
  // plateau of equally deep cells). \note allocation-free, bounded by
  // max_lookups.
  LinkPenetration deepest(
      std::span<const Pose> X_ObjectLink,
      double stop_above_m = std::numeric_limits<double>::infinity()) const noexcept;

 private:
  struct Shape {
    int link = -1;
    models::CollisionShape::Type type = models::CollisionShape::Type::box;
    Pose X_LinkShape = Pose::Identity();
    Vector3 half_m = Vector3::Zero();  // half extents of the shape's box
    double radius_m = 0.0;
    double half_length_m = 0.0;
    std::vector<Vector3> vertices_Shape;  // mesh shapes only
  };
  bool inside_shape(const Shape& shape, const Vector3& p_Shape) const noexcept;

  const ClearanceField& field_;
  double resolution_m_;
  std::size_t max_lookups_;
  const models::TriangleMesh* confirm_mesh_;
  double confirm_above_m_;
  std::size_t max_confirmations_;
  std::vector<Shape> shapes_;
};

}  // namespace planner::closing
