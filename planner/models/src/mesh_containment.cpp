// Ray-parity containment with per-axis triangle columns (see
// mesh_containment.hpp).
#include "planner/models/mesh_containment.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>

#include "planner/models/mesh_distance.hpp"

namespace planner::models {

namespace {

// Three generic ray directions (local z of these frames): tilted off every
// axis and plane a primitive's vertex lattice or a CAD model lines up with,
// so a ray grazes an edge only by rare chance, and then the other two vote.
Matrix3 ray_frame(int index) {
  const double angles[3][3] = {
      {0.3141, 0.5923, 0.2718}, {1.1414, 2.2360, 0.7320}, {2.6457, 0.8660, 1.4142}};
  const Eigen::AngleAxisd a(angles[index][0], Vector3::UnitZ());
  const Eigen::AngleAxisd b(angles[index][1], Vector3::UnitY());
  const Eigen::AngleAxisd c(angles[index][2], Vector3::UnitX());
  return (a * b * c).toRotationMatrix();
}

constexpr int kU = 0;
constexpr int kV = 1;
constexpr int kAxis = 2;

}  // namespace

MeshContainment::MeshContainment(const TriangleMesh& mesh, double bucket_size_m)
    : mesh_(mesh), bucket_size_m_(bucket_size_m) {
  low_ = Vector3::Constant(std::numeric_limits<double>::infinity());
  high_ = -low_;
  for (const Vector3& v : mesh.vertices_m) {
    low_ = low_.cwiseMin(v);
    high_ = high_.cwiseMax(v);
  }
  for (int axis = 0; axis < 3; ++axis) {
    AxisGrid& grid = grids_[static_cast<std::size_t>(axis)];
    grid.R_FrameMesh = ray_frame(axis).transpose();
    grid.vertices.reserve(mesh.vertices_m.size());
    Vector3 frame_low = Vector3::Constant(std::numeric_limits<double>::infinity());
    Vector3 frame_high = -frame_low;
    for (const Vector3& vertex : mesh.vertices_m) {
      grid.vertices.push_back(grid.R_FrameMesh * vertex);
      frame_low = frame_low.cwiseMin(grid.vertices.back());
      frame_high = frame_high.cwiseMax(grid.vertices.back());
    }
    const int u = kU;
    const int v = kV;
    grid.origin_u = frame_low[u];
    grid.origin_v = frame_low[v];
    grid.nu =
        std::max(1, static_cast<int>(std::ceil((frame_high[u] - frame_low[u]) / bucket_size_m)));
    grid.nv =
        std::max(1, static_cast<int>(std::ceil((frame_high[v] - frame_low[v]) / bucket_size_m)));
    auto cell_range = [&](const std::array<std::uint32_t, 3>& t, int& u0, int& u1, int& v0,
                          int& v1) {
      double lo_u = std::numeric_limits<double>::infinity(), hi_u = -lo_u;
      double lo_v = lo_u, hi_v = -lo_u;
      for (const std::uint32_t index : t) {
        const Vector3& p = grid.vertices[index];
        lo_u = std::min(lo_u, p[u]);
        hi_u = std::max(hi_u, p[u]);
        lo_v = std::min(lo_v, p[v]);
        hi_v = std::max(hi_v, p[v]);
      }
      u0 = std::clamp(static_cast<int>(std::floor((lo_u - grid.origin_u) / bucket_size_m)), 0,
                      grid.nu - 1);
      u1 = std::clamp(static_cast<int>(std::floor((hi_u - grid.origin_u) / bucket_size_m)), 0,
                      grid.nu - 1);
      v0 = std::clamp(static_cast<int>(std::floor((lo_v - grid.origin_v) / bucket_size_m)), 0,
                      grid.nv - 1);
      v1 = std::clamp(static_cast<int>(std::floor((hi_v - grid.origin_v) / bucket_size_m)), 0,
                      grid.nv - 1);
    };
    const auto cells = static_cast<std::size_t>(grid.nu) * static_cast<std::size_t>(grid.nv);
    std::vector<std::uint32_t> counts(cells + 1, 0);
    for (const auto& t : mesh.triangles) {
      int u0, u1, v0, v1;
      cell_range(t, u0, u1, v0, v1);
      for (int i = u0; i <= u1; ++i) {
        for (int j = v0; j <= v1; ++j) {
          ++counts[static_cast<std::size_t>(j) * static_cast<std::size_t>(grid.nu) +
                   static_cast<std::size_t>(i) + 1];
        }
      }
    }
    for (std::size_t c = 1; c <= cells; ++c)
      counts[c] += counts[c - 1];
    grid.bucket_start = counts;
    grid.triangles.resize(counts[cells]);
    std::vector<std::uint32_t> fill(counts.begin(), counts.end() - 1);
    for (std::uint32_t index = 0; index < mesh.triangles.size(); ++index) {
      int u0, u1, v0, v1;
      cell_range(mesh.triangles[index], u0, u1, v0, v1);
      for (int i = u0; i <= u1; ++i) {
        for (int j = v0; j <= v1; ++j) {
          grid.triangles[fill[static_cast<std::size_t>(j) * static_cast<std::size_t>(grid.nu) +
                              static_cast<std::size_t>(i)]++] = index;
        }
      }
    }
  }
}

bool MeshContainment::odd_crossings(const AxisGrid& grid, const Vector3& p_Mesh) const noexcept {
  const Vector3 p = grid.R_FrameMesh * p_Mesh;
  constexpr int axis = kAxis;
  constexpr int u = kU;
  constexpr int v = kV;
  const int i = static_cast<int>(std::floor((p[u] - grid.origin_u) / bucket_size_m_));
  const int j = static_cast<int>(std::floor((p[v] - grid.origin_v) / bucket_size_m_));
  if (i < 0 || j < 0 || i >= grid.nu || j >= grid.nv) {
    return false;
  }
  const std::size_t cell =
      static_cast<std::size_t>(j) * static_cast<std::size_t>(grid.nu) + static_cast<std::size_t>(i);
  int crossings = 0;
  for (std::uint32_t k = grid.bucket_start[cell]; k < grid.bucket_start[cell + 1]; ++k) {
    const auto& t = mesh_.triangles[grid.triangles[k]];
    const Vector3& a = grid.vertices[t[0]];
    const Vector3& b = grid.vertices[t[1]];
    const Vector3& c = grid.vertices[t[2]];
    // 2-D point-in-triangle in (u, v) by edge functions, then the crossing's
    // height along the axis by barycentric interpolation.
    auto edge = [&](const Vector3& from, const Vector3& to) {
      return (to[u] - from[u]) * (p[v] - from[v]) - (to[v] - from[v]) * (p[u] - from[u]);
    };
    const double wa = edge(b, c);
    const double wb = edge(c, a);
    const double wc = edge(a, b);
    const bool all_positive = wa > 0.0 && wb > 0.0 && wc > 0.0;
    const bool all_negative = wa < 0.0 && wb < 0.0 && wc < 0.0;
    if (!all_positive && !all_negative) {
      continue;  // outside, or exactly on an edge (the other rays vote)
    }
    const double sum = wa + wb + wc;
    const double height = (wa * a[axis] + wb * b[axis] + wc * c[axis]) / sum;
    if (height > p[axis]) {
      ++crossings;
    }
  }
  return (crossings % 2) == 1;
}

bool MeshContainment::contains(const Vector3& p) const noexcept {
  if ((p.array() < low_.array()).any() || (p.array() > high_.array()).any()) {
    return false;
  }
  int votes = 0;
  for (const AxisGrid& grid : grids_) {
    votes += odd_crossings(grid, p) ? 1 : 0;
  }
  return votes >= 2;
}

double MeshContainment::distance_to_surface_m(const Vector3& p) const noexcept {
  double nearest = std::numeric_limits<double>::infinity();
  for (const auto& t : mesh_.triangles) {
    const Vector3 q = closest_point_on_triangle(p, mesh_.vertices_m[t[0]], mesh_.vertices_m[t[1]],
                                                mesh_.vertices_m[t[2]]);
    nearest = std::min(nearest, (p - q).squaredNorm());
  }
  return std::sqrt(nearest);
}

}  // namespace planner::models
