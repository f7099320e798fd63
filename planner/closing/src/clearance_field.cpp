// Trilinear clearance grid (see clearance_field.hpp).
#include "planner/closing/clearance_field.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace planner::closing {

ClearanceField::ClearanceField(const models::ObjectModel& object,
                               const models::SignedDistanceField& exact,
                               ClearanceFieldOptions options)
    : exact_(exact), obstacles_(object.obstacles), cell_size_m_(options.cell_size_m) {
  if (!(options.cell_size_m > 0.0) || !(options.margin_m >= 0.0)) {
    throw std::invalid_argument("ClearanceField: cell size must be > 0 and margin >= 0");
  }
  const models::Aabb box = models::bounds(object.mesh);
  origin_ = box.min - Vector3::Constant(options.margin_m);
  const Vector3 extent = box.max + Vector3::Constant(options.margin_m) - origin_;
  nx_ = static_cast<int>(std::ceil(extent.x() / cell_size_m_)) + 1;
  ny_ = static_cast<int>(std::ceil(extent.y() / cell_size_m_)) + 1;
  nz_ = static_cast<int>(std::ceil(extent.z() / cell_size_m_)) + 1;
  far_corner_ = origin_ + cell_size_m_ * Vector3(nx_ - 1, ny_ - 1, nz_ - 1);
  values_.resize(static_cast<std::size_t>(nx_) * static_cast<std::size_t>(ny_) *
                 static_cast<std::size_t>(nz_));
  std::size_t index = 0;
  for (int k = 0; k < nz_; ++k) {
    for (int j = 0; j < ny_; ++j) {
      for (int i = 0; i < nx_; ++i) {
        const Vector3 p = origin_ + cell_size_m_ * Vector3(i, j, k);
        const double d = std::min(exact.distance(p), obstacles_.signed_distance(p));
        values_[index++] = static_cast<float>(d);
      }
    }
  }
}

double ClearanceField::distance(const Vector3& p_Object) const noexcept {
  const Vector3 clamped = p_Object.cwiseMax(origin_).cwiseMin(far_corner_);
  const double beyond = (p_Object - clamped).norm();
  const Vector3 cell = (clamped - origin_) / cell_size_m_;
  const int i = std::clamp(static_cast<int>(cell.x()), 0, nx_ - 2);
  const int j = std::clamp(static_cast<int>(cell.y()), 0, ny_ - 2);
  const int k = std::clamp(static_cast<int>(cell.z()), 0, nz_ - 2);
  const double fx = cell.x() - i;
  const double fy = cell.y() - j;
  const double fz = cell.z() - k;
  const double c00 = node(i, j, k) * (1 - fx) + node(i + 1, j, k) * fx;
  const double c10 = node(i, j + 1, k) * (1 - fx) + node(i + 1, j + 1, k) * fx;
  const double c01 = node(i, j, k + 1) * (1 - fx) + node(i + 1, j, k + 1) * fx;
  const double c11 = node(i, j + 1, k + 1) * (1 - fx) + node(i + 1, j + 1, k + 1) * fx;
  const double inside = (c00 * (1 - fy) + c10 * fy) * (1 - fz) + (c01 * (1 - fy) + c11 * fy) * fz;
  if (beyond == 0.0) {
    return inside;
  }
  // Past the grid: the obstacles (a large table) are measured exactly, the
  // object through the border value plus the distance to it.
  return std::min(inside + beyond, obstacles_.signed_distance(p_Object));
}

}  // namespace planner::closing
