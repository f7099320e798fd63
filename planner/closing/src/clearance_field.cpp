// Trilinear clearance grid (see clearance_field.hpp).
#include "planner/closing/clearance_field.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace planner::closing {

ClearanceField::ClearanceField(const models::ObjectModel& object,
                               const models::SignedDistanceField& exact,
                               ClearanceFieldOptions options)
    : exact_(exact),
      obstacles_(object.obstacles),
      cell_size_m_(options.cell_size_m),
      inverse_cell_size_(1.0 / options.cell_size_m) {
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
  // The common case, a point inside the grid, without the clamp, the norm
  // and the divisions of the general path below (the closer's clearance
  // bounds read this tens of thousands of times per closing).
  const double x = (p_Object.x() - origin_.x()) * inverse_cell_size_;
  const double y = (p_Object.y() - origin_.y()) * inverse_cell_size_;
  const double z = (p_Object.z() - origin_.z()) * inverse_cell_size_;
  if (x >= 0.0 && y >= 0.0 && z >= 0.0 && x <= nx_ - 1 && y <= ny_ - 1 && z <= nz_ - 1) {
    return interpolate(x, y, z);
  }
  const Vector3 clamped = p_Object.cwiseMax(origin_).cwiseMin(far_corner_);
  const double beyond = (p_Object - clamped).norm();
  const Vector3 cell = (clamped - origin_) * inverse_cell_size_;
  const double inside = interpolate(cell.x(), cell.y(), cell.z());
  // Past the grid: the obstacles (a large table) are measured exactly, the
  // object through the border value plus the distance to it.
  return std::min(inside + beyond, obstacles_.signed_distance(p_Object));
}

double ClearanceField::interpolate(double x, double y, double z) const noexcept {
  const int i = std::min(static_cast<int>(x), nx_ - 2);
  const int j = std::min(static_cast<int>(y), ny_ - 2);
  const int k = std::min(static_cast<int>(z), nz_ - 2);
  const double fx = x - i;
  const double fy = y - j;
  const double fz = z - k;
  const std::size_t row = static_cast<std::size_t>(nx_);
  const std::size_t slice = row * static_cast<std::size_t>(ny_);
  const float* corner = &values_[static_cast<std::size_t>(k) * slice +
                                 static_cast<std::size_t>(j) * row + static_cast<std::size_t>(i)];
  const double c00 = corner[0] * (1 - fx) + corner[1] * fx;
  const double c10 = corner[row] * (1 - fx) + corner[row + 1] * fx;
  const double c01 = corner[slice] * (1 - fx) + corner[slice + 1] * fx;
  const double c11 = corner[slice + row] * (1 - fx) + corner[slice + row + 1] * fx;
  return (c00 * (1 - fy) + c10 * fy) * (1 - fz) + (c01 * (1 - fy) + c11 * fy) * fz;
}

}  // namespace planner::closing
