// The closing check's distance lookup: a float grid of the signed distance to
// the object and its obstacles together, sampled once from the object's exact
// distance field and the obstacles' analytic distances, then read by
// trilinear interpolation (a few ns, against a few hundred for the exact
// closest-triangle query). It only sizes conservative-advancement steps; the
// ODE collision check decides contact, so interpolation error costs at most
// a bisection step. Keeps a reference to the exact field (exact_distance).
// Immutable after construction; share across threads.
#pragma once

#include <algorithm>
#include <vector>

#include "planner/core/pose.hpp"
#include "planner/models/object_model.hpp"
#include "planner/models/obstacle_distance_field.hpp"
#include "planner/models/signed_distance_field.hpp"

namespace planner::closing {

struct ClearanceFieldOptions {
  double cell_size_m = 0.003;
  double margin_m = 0.06;  // grid extends this far past the object's bounds
};

class ClearanceField {
 public:
  ClearanceField(const models::ObjectModel& object, const models::SignedDistanceField& exact,
                 ClearanceFieldOptions options = {});

  // Signed distance (negative inside) to the object or an obstacle, whichever
  // is nearer, of a point in the object frame. \note allocation-free.
  double distance(const Vector3& p_Object) const noexcept;

  // The same distance measured exactly (the object's closest triangles and
  // the obstacles' analytic distances, no interpolation), for checks that
  // must not inherit the grid's error (posture_validity.hpp).
  double obstacle_distance(const Vector3& p_Object) const noexcept {
    return obstacles_.signed_distance(p_Object);
  }
  double exact_distance(const Vector3& p_Object) const noexcept {
    return std::min(exact_.distance(p_Object), obstacles_.signed_distance(p_Object));
  }

  std::size_t node_count() const noexcept { return values_.size(); }

 private:
  // Trilinear value at grid coordinates (cells from the origin), each in
  // [0, n - 1].
  double interpolate(double x, double y, double z) const noexcept;

  const models::SignedDistanceField& exact_;  // must outlive this field
  models::ObstacleDistanceField obstacles_;
  Vector3 origin_ = Vector3::Zero();
  Vector3 far_corner_ = Vector3::Zero();
  double cell_size_m_ = 0.0;
  double inverse_cell_size_ = 0.0;
  int nx_ = 0, ny_ = 0, nz_ = 0;
  std::vector<float> values_;
};

}  // namespace planner::closing
