// Signed-distance grid construction in the manner of Bridson's SDFGen
// (exact distances in a band, closest-triangle fast sweeping, signed ray
// crossings along x), pseudo-normals, and the refined query.
#include "planner/models/signed_distance_field.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <numbers>
#include <stdexcept>

#include "planner/models/mesh_distance.hpp"

namespace planner::models {
namespace {

struct Grid {
  Vector3 origin;
  double h;
  int nx, ny, nz;
  std::size_t index(int i, int j, int k) const {
    return (static_cast<std::size_t>(k) * static_cast<std::size_t>(ny) +
            static_cast<std::size_t>(j)) *
               static_cast<std::size_t>(nx) +
           static_cast<std::size_t>(i);
  }
  Vector3 node(int i, int j, int k) const { return origin + h * Vector3(i, j, k); }
};

double triangle_distance(const TriangleMesh& mesh, std::size_t t, const Vector3& p) {
  const auto& tri = mesh.triangles[t];
  return (closest_point_on_triangle(p, mesh.vertices_m[tri[0]], mesh.vertices_m[tri[1]],
                                    mesh.vertices_m[tri[2]]) -
          p)
      .norm();
}

void sweep(const TriangleMesh& mesh, const Grid& g, std::vector<double>& phi,
           std::vector<int>& closest, int di, int dj, int dk) {
  const int i0 = di > 0 ? 1 : g.nx - 2, i1 = di > 0 ? g.nx : -1;
  const int j0 = dj > 0 ? 1 : g.ny - 2, j1 = dj > 0 ? g.ny : -1;
  const int k0 = dk > 0 ? 1 : g.nz - 2, k1 = dk > 0 ? g.nz : -1;
  for (int k = k0; k != k1; k += dk) {
    for (int j = j0; j != j1; j += dj) {
      for (int i = i0; i != i1; i += di) {
        const std::size_t here = g.index(i, j, k);
        const Vector3 p = g.node(i, j, k);
        for (int neighbour = 1; neighbour < 8; ++neighbour) {
          const int ni = i - ((neighbour & 1) ? di : 0);
          const int nj = j - ((neighbour & 2) ? dj : 0);
          const int nk = k - ((neighbour & 4) ? dk : 0);
          const int candidate = closest[g.index(ni, nj, nk)];
          if (candidate < 0 || candidate == closest[here]) {
            continue;
          }
          const double d = triangle_distance(mesh, static_cast<std::size_t>(candidate), p);
          if (d < phi[here]) {
            phi[here] = d;
            closest[here] = candidate;
          }
        }
      }
    }
  }
}

double corner_angle(const Vector3& at, const Vector3& u, const Vector3& v) {
  const Vector3 a = (u - at).normalized();
  const Vector3 b = (v - at).normalized();
  return std::acos(std::clamp(a.dot(b), -1.0, 1.0));
}

}  // namespace

SignedDistanceField::SignedDistanceField(const TriangleMesh& mesh, SdfOptions options) {
  validate_mesh(mesh, "signed distance field");
  if (!(options.cell_size_m > 0.0) || !(options.margin_m >= 0.0)) {
    throw std::invalid_argument("signed distance field: cell size must be > 0 and margin >= 0");
  }
  const Aabb box = bounds(mesh);
  cell_size_m_ = options.cell_size_m;
  origin_ = box.min - Vector3::Constant(options.margin_m);
  const Vector3 extent = box.max - box.min + Vector3::Constant(2.0 * options.margin_m);
  nx_ = static_cast<int>(std::ceil(extent.x() / cell_size_m_)) + 1;
  ny_ = static_cast<int>(std::ceil(extent.y() / cell_size_m_)) + 1;
  nz_ = static_cast<int>(std::ceil(extent.z() / cell_size_m_)) + 1;
  const Grid g{origin_, cell_size_m_, nx_, ny_, nz_};
  const std::size_t count =
      static_cast<std::size_t>(nx_) * static_cast<std::size_t>(ny_) * static_cast<std::size_t>(nz_);
  std::vector<double> phi(count, std::numeric_limits<double>::infinity());
  std::vector<int> closest(count, -1);
  std::vector<int> crossings(count, 0);
  // Tiny offsets keep the crossing rays off vertices and edges that lie
  // exactly on grid lines (axes of lathed objects); the sign is that of a
  // point 1e-7 m away from the node, which is harmless.
  const double ray_dy = 1.234567e-7;
  const double ray_dz = 2.345678e-7;
  constexpr int band = 2;  // cells around each triangle measured exactly
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    const auto& tri = mesh.triangles[t];
    const Vector3& a = mesh.vertices_m[tri[0]];
    const Vector3& b = mesh.vertices_m[tri[1]];
    const Vector3& c = mesh.vertices_m[tri[2]];
    const Vector3 low = (a.cwiseMin(b).cwiseMin(c) - origin_) / cell_size_m_;
    const Vector3 high = (a.cwiseMax(b).cwiseMax(c) - origin_) / cell_size_m_;
    const int i0 = std::clamp(static_cast<int>(std::floor(low.x())) - band, 0, nx_ - 1);
    const int i1 = std::clamp(static_cast<int>(std::ceil(high.x())) + band, 0, nx_ - 1);
    const int j0 = std::clamp(static_cast<int>(std::floor(low.y())) - band, 0, ny_ - 1);
    const int j1 = std::clamp(static_cast<int>(std::ceil(high.y())) + band, 0, ny_ - 1);
    const int k0 = std::clamp(static_cast<int>(std::floor(low.z())) - band, 0, nz_ - 1);
    const int k1 = std::clamp(static_cast<int>(std::ceil(high.z())) + band, 0, nz_ - 1);
    for (int k = k0; k <= k1; ++k) {
      for (int j = j0; j <= j1; ++j) {
        for (int i = i0; i <= i1; ++i) {
          const std::size_t here = g.index(i, j, k);
          const double d = triangle_distance(mesh, t, g.node(i, j, k));
          if (d < phi[here]) {
            phi[here] = d;
            closest[here] = static_cast<int>(t);
          }
        }
        // Signed crossing of the ray from -x along grid row (j, k).
        const double y = origin_.y() + j * cell_size_m_ + ray_dy;
        const double z = origin_.z() + k * cell_size_m_ + ray_dz;
        const double area = (b.y() - a.y()) * (c.z() - a.z()) - (c.y() - a.y()) * (b.z() - a.z());
        if (std::abs(area) < 1e-30) {
          continue;  // triangle parallel to x: the ray never crosses it
        }
        const double wa = ((b.y() - y) * (c.z() - z) - (c.y() - y) * (b.z() - z)) / area;
        const double wb = ((c.y() - y) * (a.z() - z) - (a.y() - y) * (c.z() - z)) / area;
        const double wc = 1.0 - wa - wb;
        if (wa < 0.0 || wb < 0.0 || wc < 0.0) {
          continue;
        }
        const double x = wa * a.x() + wb * b.x() + wc * c.x();
        const int first_after = static_cast<int>(std::ceil((x - origin_.x()) / cell_size_m_));
        if (first_after < nx_) {
          // Entering an outward-oriented shell crosses a face whose normal
          // has negative x (area < 0 here): count +1 from there on.
          crossings[g.index(std::max(first_after, 0), j, k)] += area < 0.0 ? 1 : -1;
        }
      }
    }
  }
  for (int pass = 0; pass < 2; ++pass) {
    for (int direction = 0; direction < 8; ++direction) {
      sweep(mesh, g, phi, closest, (direction & 1) ? -1 : 1, (direction & 2) ? -1 : 1,
            (direction & 4) ? -1 : 1);
    }
  }
  values_.resize(count);
  for (int k = 0; k < nz_; ++k) {
    for (int j = 0; j < ny_; ++j) {
      int winding = 0;
      for (int i = 0; i < nx_; ++i) {
        const std::size_t here = g.index(i, j, k);
        winding += crossings[here];
        values_[here] = static_cast<float>(winding > 0 ? -phi[here] : phi[here]);
      }
    }
  }
  closest_triangle_.assign(closest.begin(), closest.end());
  // Pseudo-normals: faces; edges = sum of the two adjacent face normals;
  // vertices = angle-weighted sum of the incident face normals.
  const std::size_t triangle_count = mesh.triangles.size();
  triangles_.resize(triangle_count);
  face_normals_.resize(triangle_count);
  std::vector<Vector3> vertex_sum(mesh.vertices_m.size(), Vector3::Zero());
  std::map<std::pair<std::uint32_t, std::uint32_t>, Vector3> edge_sum;
  for (std::size_t t = 0; t < triangle_count; ++t) {
    const auto& tri = mesh.triangles[t];
    for (std::size_t corner = 0; corner < 3; ++corner) {
      triangles_[t][corner] = mesh.vertices_m[tri[corner]];
    }
    const Vector3 cross =
        (triangles_[t][1] - triangles_[t][0]).cross(triangles_[t][2] - triangles_[t][0]);
    const double norm = cross.norm();
    face_normals_[t] = norm > 0.0 ? Vector3(cross / norm) : Vector3(Vector3::UnitZ());
    for (std::size_t corner = 0; corner < 3; ++corner) {
      const std::uint32_t v = tri[corner];
      const std::uint32_t next = tri[(corner + 1) % 3];
      vertex_sum[v] += corner_angle(triangles_[t][corner], triangles_[t][(corner + 1) % 3],
                                    triangles_[t][(corner + 2) % 3]) *
                       face_normals_[t];
      // try_emplace with an explicit zero: Eigen vectors default-construct
      // uninitialised.
      edge_sum.try_emplace({std::min(v, next), std::max(v, next)}, Vector3::Zero()).first->second +=
          face_normals_[t];
    }
  }
  edge_normals_.resize(triangle_count);
  vertex_normals_.resize(triangle_count);
  for (std::size_t t = 0; t < triangle_count; ++t) {
    const auto& tri = mesh.triangles[t];
    for (std::size_t corner = 0; corner < 3; ++corner) {
      const std::uint32_t v = tri[corner];
      const std::uint32_t next = tri[(corner + 1) % 3];
      edge_normals_[t][corner] = edge_sum.at({std::min(v, next), std::max(v, next)});
      vertex_normals_[t][corner] = vertex_sum[v];
    }
  }
}

Vector3 SignedDistanceField::grid_max() const noexcept {
  return origin_ + cell_size_m_ * Vector3(nx_ - 1, ny_ - 1, nz_ - 1);
}

double SignedDistanceField::trilinear(const Vector3& clamped, Vector3* gradient) const noexcept {
  const Vector3 cell = (clamped - origin_) / cell_size_m_;
  const int i = std::min(static_cast<int>(cell.x()), nx_ - 2);
  const int j = std::min(static_cast<int>(cell.y()), ny_ - 2);
  const int k = std::min(static_cast<int>(cell.z()), nz_ - 2);
  const double fx = cell.x() - i;
  const double fy = cell.y() - j;
  const double fz = cell.z() - k;
  const auto sy = static_cast<std::size_t>(nx_);
  const std::size_t sz = sy * static_cast<std::size_t>(ny_);
  const std::size_t base = static_cast<std::size_t>(k) * sz + static_cast<std::size_t>(j) * sy +
                           static_cast<std::size_t>(i);
  const double v000 = values_[base], v100 = values_[base + 1];
  const double v010 = values_[base + sy], v110 = values_[base + sy + 1];
  const double v001 = values_[base + sz], v101 = values_[base + sz + 1];
  const double v011 = values_[base + sz + sy], v111 = values_[base + sz + sy + 1];
  const double c00 = v000 + fx * (v100 - v000);
  const double c10 = v010 + fx * (v110 - v010);
  const double c01 = v001 + fx * (v101 - v001);
  const double c11 = v011 + fx * (v111 - v011);
  const double c0 = c00 + fy * (c10 - c00);
  const double c1 = c01 + fy * (c11 - c01);
  if (gradient != nullptr) {
    const double dx0 = (v100 - v000) + fy * ((v110 - v010) - (v100 - v000));
    const double dx1 = (v101 - v001) + fy * ((v111 - v011) - (v101 - v001));
    *gradient =
        Vector3(dx0 + fz * (dx1 - dx0), (c10 - c00) + fz * ((c11 - c01) - (c10 - c00)), c1 - c0);
  }
  return c0 + fz * (c1 - c0);
}

double SignedDistanceField::coarse_distance(const Vector3& p_Object) const noexcept {
  const Vector3 clamped = p_Object.cwiseMax(origin_).cwiseMin(grid_max());
  return trilinear(clamped, nullptr) + (p_Object - clamped).norm();
}

SignedDistanceField::Result SignedDistanceField::query(const Vector3& p_Object) const noexcept {
  const Vector3 clamped = p_Object.cwiseMax(origin_).cwiseMin(grid_max());
  const Vector3 outside = p_Object - clamped;
  const double beyond = outside.norm();
  if (beyond > 0.0) {
    // Past the grid (at least the margin from the object): the far field.
    Vector3 gradient;
    const double d = trilinear(clamped, &gradient) + beyond;
    const Vector3 normal = outside / beyond;
    return {d, normal, p_Object - d * normal};
  }
  const Vector3 cell = (p_Object - origin_) / cell_size_m_;
  const int i = std::min(static_cast<int>(cell.x()), nx_ - 2);
  const int j = std::min(static_cast<int>(cell.y()), ny_ - 2);
  const int k = std::min(static_cast<int>(cell.z()), nz_ - 2);
  const auto sy = static_cast<std::size_t>(nx_);
  const std::size_t sz = sy * static_cast<std::size_t>(ny_);
  const std::size_t base = static_cast<std::size_t>(k) * sz + static_cast<std::size_t>(j) * sy +
                           static_cast<std::size_t>(i);
  const std::size_t corners[8] = {base,      base + 1,      base + sy,      base + sy + 1,
                                  base + sz, base + sz + 1, base + sz + sy, base + sz + sy + 1};
  std::int32_t seen[8];
  int seen_count = 0;
  double best_squared = std::numeric_limits<double>::infinity();
  Vector3 best_point = p_Object;
  Vector3 best_pseudo_normal = Vector3::UnitZ();
  Vector3 best_face_normal = Vector3::UnitZ();
  for (const std::size_t corner : corners) {
    const std::int32_t t = closest_triangle_[corner];
    bool duplicate = t < 0;
    for (int s = 0; s < seen_count && !duplicate; ++s) {
      duplicate = seen[s] == t;
    }
    if (duplicate) {
      continue;
    }
    seen[seen_count++] = t;
    const auto index = static_cast<std::size_t>(t);
    const auto& tri = triangles_[index];
    TriangleFeature feature{};
    const Vector3 q = closest_point_on_triangle(p_Object, tri[0], tri[1], tri[2], feature);
    const double squared = (q - p_Object).squaredNorm();
    if (squared < best_squared) {
      best_squared = squared;
      best_point = q;
      best_face_normal = face_normals_[index];
      switch (feature) {
        case TriangleFeature::face:
          best_pseudo_normal = face_normals_[index];
          break;
        case TriangleFeature::edge_ab:
          best_pseudo_normal = edge_normals_[index][0];
          break;
        case TriangleFeature::edge_bc:
          best_pseudo_normal = edge_normals_[index][1];
          break;
        case TriangleFeature::edge_ca:
          best_pseudo_normal = edge_normals_[index][2];
          break;
        case TriangleFeature::vertex_a:
          best_pseudo_normal = vertex_normals_[index][0];
          break;
        case TriangleFeature::vertex_b:
          best_pseudo_normal = vertex_normals_[index][1];
          break;
        case TriangleFeature::vertex_c:
          best_pseudo_normal = vertex_normals_[index][2];
          break;
      }
    }
  }
  const double unsigned_distance = std::sqrt(best_squared);
  const Vector3 offset = p_Object - best_point;
  const bool inside = offset.dot(best_pseudo_normal) < 0.0;
  const Vector3 normal = unsigned_distance > 1e-12
                             ? Vector3((inside ? -offset : offset) / unsigned_distance)
                             : best_face_normal;
  return {inside ? -unsigned_distance : unsigned_distance, normal, best_point};
}

double SignedDistanceField::distance(const Vector3& p_Object) const noexcept {
  return query(p_Object).distance;
}

double SignedDistanceField::distance_and_normal(const Vector3& p_Object,
                                                Vector3& normal) const noexcept {
  const Result result = query(p_Object);
  normal = result.normal;
  return result.distance;
}

Vector3 SignedDistanceField::closest_point(const Vector3& p_Object) const noexcept {
  return query(p_Object).closest;
}

}  // namespace planner::models
