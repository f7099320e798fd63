// Point-in-mesh by ray parity, for checking the planner's geometry with a
// method that shares nothing with its distance field or ODE: rays from the
// point along three fixed directions, tilted off the axes (a primitive's
// vertex lattice lines up with the axes, and an axis ray in the plane of its
// edges misses crossings), count the triangles they cross (odd = inside);
// the majority decides, so a ray that grazes an edge is outvoted. Each
// direction has a 2-D grid of triangle buckets across it, so a query visits
// only the triangles in its column. For closed meshes; overlapping shells count
// as inside where an odd number of them overlap (use winding_number for
// those). Built once; queries const, allocation-free, thread-safe.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "planner/models/triangle_mesh.hpp"

namespace planner::models {

class MeshContainment {
 public:
  explicit MeshContainment(const TriangleMesh& mesh, double bucket_size_m = 0.004);

  bool contains(const Vector3& p) const noexcept;
  // The mesh's bounds (nothing outside them is contained).
  const Vector3& low() const noexcept { return low_; }
  const Vector3& high() const noexcept { return high_; }

  // Exact distance to the surface (closest triangle, brute force): for the
  // few points contains() finds inside. O(triangles).
  double distance_to_surface_m(const Vector3& p) const noexcept;

 private:
  struct AxisGrid {
    // The ray runs along this frame's z; buckets over its x and y.
    Matrix3 R_FrameMesh = Matrix3::Identity();
    std::vector<Vector3> vertices;  // the mesh's, in this frame
    double origin_u = 0.0, origin_v = 0.0;
    int nu = 0, nv = 0;
    std::vector<std::uint32_t> bucket_start;  // nu * nv + 1 offsets
    std::vector<std::uint32_t> triangles;
  };
  bool odd_crossings(const AxisGrid& grid, const Vector3& p) const noexcept;

  TriangleMesh mesh_;  // a copy: the checker outlives any temporary it was built from
  double bucket_size_m_;
  Vector3 low_ = Vector3::Zero();
  Vector3 high_ = Vector3::Zero();
  std::array<AxisGrid, 3> grids_;
};

}  // namespace planner::models
