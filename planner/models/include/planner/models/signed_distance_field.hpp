// Signed distance from a point to an object's surface, with the outward
// normal at the closest point: the planner's inner-loop query for virtual
// contacts (state-of-the-art.md §2.2: ODE has no general distance query).
// Built once per object; queries are const, allocation-free, thread-safe.
//
// Why not plain trilinear interpolation: with a 2 mm grid it misses the
// 0.5 mm target at sharp edges and thin walls (measured 0.52 mm on the
// cylinder rim, 0.82 mm on the glass's 2.5 mm wall), and a finer grid costs
// memory and seconds of set-up per object. So every grid node also stores
// its closest triangle, and a query measures the exact distance to the
// (deduplicated) closest triangles of its cell's 8 corners: exact whenever
// the true closest triangle is among them, which holds near the surface.
// The sign comes from the angle-weighted pseudo-normal of the closest
// feature (Baerentzen & Aanaes 2005), exact for closed meshes.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "planner/models/triangle_mesh.hpp"

namespace planner::models {

struct SdfOptions {
  double cell_size_m = 0.003;
  double margin_m = 0.06;  // grid extends this far past the mesh bounds
};

class SignedDistanceField {
 public:
  // Throws on an invalid mesh or options (load time).
  explicit SignedDistanceField(const TriangleMesh& mesh, SdfOptions options = {});

  // Signed distance (negative inside), point in the object frame. Beyond the
  // grid: the coarse value at the border plus the distance to the grid box.
  double distance(const Vector3& p_Object) const noexcept;

  // Also the unit outward normal: from the closest surface point toward p
  // outside, away from p inside; the face normal when p is on the surface.
  double distance_and_normal(const Vector3& p_Object, Vector3& normal) const noexcept;

  // Closest surface point (exact within the grid).
  Vector3 closest_point(const Vector3& p_Object) const noexcept;

  // Trilinear interpolation of the node distances only: about twice as fast,
  // errors up to about half a cell at edges and thin walls. For quick
  // far-field rejections (for example "more than 5 cm away").
  double coarse_distance(const Vector3& p_Object) const noexcept;

  double cell_size_m() const noexcept { return cell_size_m_; }
  const Vector3& grid_min() const noexcept { return origin_; }
  Vector3 grid_max() const noexcept;
  std::size_t node_count() const noexcept { return values_.size(); }

 private:
  struct Result {
    double distance;
    Vector3 normal;
    Vector3 closest;
  };
  Result query(const Vector3& p_Object) const noexcept;
  double trilinear(const Vector3& clamped, Vector3* gradient) const noexcept;

  Vector3 origin_ = Vector3::Zero();
  double cell_size_m_ = 0.0;
  int nx_ = 0, ny_ = 0, nz_ = 0;
  std::vector<float> values_;                      // node distances, x fastest
  std::vector<std::int32_t> closest_triangle_;     // per node
  std::vector<std::array<Vector3, 3>> triangles_;  // corner positions
  std::vector<Vector3> face_normals_;
  std::vector<std::array<Vector3, 3>> edge_normals_;    // per triangle: ab, bc, ca
  std::vector<std::array<Vector3, 3>> vertex_normals_;  // per triangle corner
};

}  // namespace planner::models
