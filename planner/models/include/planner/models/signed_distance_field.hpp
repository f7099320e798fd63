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

#include "planner/models/mesh_distance.hpp"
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
  const Vector3& grid_max() const noexcept { return grid_max_; }
  std::size_t node_count() const noexcept { return values_.size(); }

 private:
  struct Result {
    double distance;
    Vector3 normal;
    Vector3 closest;
  };
  Result query(const Vector3& p_Object) const noexcept;
  double trilinear(const Vector3& clamped, Vector3* gradient) const noexcept;

  // Corner a, edges ab and ac and their dot products, so that a query's
  // closest-point test needs two dot products instead of six.
  struct QueryTriangle {
    Vector3 a;
    Vector3 ab;
    Vector3 ac;
    double ab_ab = 0.0;
    double ab_ac = 0.0;
    double ac_ac = 0.0;
  };

  Vector3 origin_ = Vector3::Zero();
  Vector3 grid_max_ = Vector3::Zero();
  double cell_size_m_ = 0.0;
  int nx_ = 0, ny_ = 0, nz_ = 0;
  std::vector<float> values_;  // node distances, x fastest
  // The query's candidates, per cell (x fastest): the distinct closest
  // triangles of its 8 corner nodes, found once here instead of gathering
  // and deduplicating 8 node entries per query. cell_list_start_ points into
  // cell_lists_ at a count followed by that many triangle indices; cells
  // with the same set share one list.
  std::vector<std::uint32_t> cell_list_start_;
  std::vector<std::int32_t> cell_lists_;
  std::vector<QueryTriangle> triangles_;
  // Per triangle, indexed by TriangleFeature (vertices a, b, c, edges ab,
  // bc, ca, face), so the sign test needs no switch.
  std::vector<std::array<Vector3, 7>> pseudo_normals_;

  // Fills cell_list_start_ and cell_lists_ from each node's closest triangle.
  void build_cell_lists(const std::vector<int>& closest);
  static Vector3 closest_point_on(const QueryTriangle& tri, const Vector3& p,
                                  TriangleFeature& feature) noexcept;
};

}  // namespace planner::models
