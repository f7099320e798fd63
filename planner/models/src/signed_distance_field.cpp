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
#include <unordered_map>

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

// Keys the per-cell candidate sets: hashing beats ordered compares over the
// ~10^5-10^6 cells of a grid.
struct TriangleSetHash {
  std::size_t operator()(const std::array<std::int32_t, 8>& set) const noexcept {
    std::uint64_t h = 1469598103934665603ull;
    for (const std::int32_t t : set) {
      h = (h ^ static_cast<std::uint32_t>(t)) * 1099511628211ull;
    }
    return static_cast<std::size_t>(h);
  }
};

double corner_angle(const Vector3& at, const Vector3& u, const Vector3& v) {
  const Vector3 a = (u - at).normalized();
  const Vector3 b = (v - at).normalized();
  return std::acos(std::clamp(a.dot(b), -1.0, 1.0));
}

}  // namespace

// Ericson's closest point on a triangle (Real-Time Collision Detection
// §5.1.5, as in mesh_distance.cpp) with d3..d6 derived from d1, d2 and the
// stored edge dot products: ab.(p-b) = ab.(p-a) - ab.ab, and so on.
Vector3 SignedDistanceField::closest_point_on(const QueryTriangle& tri, const Vector3& p,
                                              TriangleFeature& feature) noexcept {
  const Vector3 ap = p - tri.a;
  const double d1 = tri.ab.dot(ap);
  const double d2 = tri.ac.dot(ap);
  if (d1 <= 0.0 && d2 <= 0.0) {
    feature = TriangleFeature::vertex_a;
    return tri.a;
  }
  const double d3 = d1 - tri.ab_ab;
  const double d4 = d2 - tri.ab_ac;
  if (d3 >= 0.0 && d4 <= d3) {
    feature = TriangleFeature::vertex_b;
    return tri.a + tri.ab;
  }
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0.0 && d1 >= 0.0 && d3 <= 0.0) {
    feature = TriangleFeature::edge_ab;
    return tri.a + tri.ab * (d1 / tri.ab_ab);
  }
  const double d5 = d1 - tri.ab_ac;
  const double d6 = d2 - tri.ac_ac;
  if (d6 >= 0.0 && d5 <= d6) {
    feature = TriangleFeature::vertex_c;
    return tri.a + tri.ac;
  }
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0.0 && d2 >= 0.0 && d6 <= 0.0) {
    feature = TriangleFeature::edge_ca;
    return tri.a + tri.ac * (d2 / tri.ac_ac);
  }
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0.0 && (d4 - d3) >= 0.0 && (d5 - d6) >= 0.0) {
    feature = TriangleFeature::edge_bc;
    const double along_bc = (d4 - d3) / ((d4 - d3) + (d5 - d6));
    return tri.a + tri.ab + (tri.ac - tri.ab) * along_bc;
  }
  feature = TriangleFeature::face;
  const double denominator = 1.0 / (va + vb + vc);
  return tri.a + tri.ab * (vb * denominator) + tri.ac * (vc * denominator);
}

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
  grid_max_ = origin_ + cell_size_m_ * Vector3(nx_ - 1, ny_ - 1, nz_ - 1);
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
  build_cell_lists(closest);
  // Pseudo-normals: faces; edges = sum of the two adjacent face normals;
  // vertices = angle-weighted sum of the incident face normals.
  const std::size_t triangle_count = mesh.triangles.size();
  std::vector<std::array<Vector3, 3>> corners(triangle_count);
  std::vector<Vector3> face_normals(triangle_count);
  std::vector<Vector3> vertex_sum(mesh.vertices_m.size(), Vector3::Zero());
  std::map<std::pair<std::uint32_t, std::uint32_t>, Vector3> edge_sum;
  for (std::size_t t = 0; t < triangle_count; ++t) {
    const auto& tri = mesh.triangles[t];
    for (std::size_t corner = 0; corner < 3; ++corner) {
      corners[t][corner] = mesh.vertices_m[tri[corner]];
    }
    const Vector3 cross = (corners[t][1] - corners[t][0]).cross(corners[t][2] - corners[t][0]);
    const double norm = cross.norm();
    face_normals[t] = norm > 0.0 ? Vector3(cross / norm) : Vector3(Vector3::UnitZ());
    for (std::size_t corner = 0; corner < 3; ++corner) {
      const std::uint32_t v = tri[corner];
      const std::uint32_t next = tri[(corner + 1) % 3];
      vertex_sum[v] += corner_angle(corners[t][corner], corners[t][(corner + 1) % 3],
                                    corners[t][(corner + 2) % 3]) *
                       face_normals[t];
      // try_emplace with an explicit zero: Eigen vectors default-construct
      // uninitialised.
      edge_sum.try_emplace({std::min(v, next), std::max(v, next)}, Vector3::Zero()).first->second +=
          face_normals[t];
    }
  }
  const auto edge_normal = [&](std::uint32_t v, std::uint32_t w) -> const Vector3& {
    return edge_sum.at({std::min(v, w), std::max(v, w)});
  };
  triangles_.resize(triangle_count);
  pseudo_normals_.resize(triangle_count);
  for (std::size_t t = 0; t < triangle_count; ++t) {
    const auto& tri = mesh.triangles[t];
    const Vector3 ab = corners[t][1] - corners[t][0];
    const Vector3 ac = corners[t][2] - corners[t][0];
    triangles_[t] = {corners[t][0], ab, ac, ab.dot(ab), ab.dot(ac), ac.dot(ac)};
    auto& normals = pseudo_normals_[t];
    normals[static_cast<std::size_t>(TriangleFeature::vertex_a)] = vertex_sum[tri[0]];
    normals[static_cast<std::size_t>(TriangleFeature::vertex_b)] = vertex_sum[tri[1]];
    normals[static_cast<std::size_t>(TriangleFeature::vertex_c)] = vertex_sum[tri[2]];
    normals[static_cast<std::size_t>(TriangleFeature::edge_ab)] = edge_normal(tri[0], tri[1]);
    normals[static_cast<std::size_t>(TriangleFeature::edge_bc)] = edge_normal(tri[1], tri[2]);
    normals[static_cast<std::size_t>(TriangleFeature::edge_ca)] = edge_normal(tri[2], tri[0]);
    normals[static_cast<std::size_t>(TriangleFeature::face)] = face_normals[t];
  }
}

void SignedDistanceField::build_cell_lists(const std::vector<int>& closest) {
  const Grid g{origin_, cell_size_m_, nx_, ny_, nz_};
  const auto cells_x = static_cast<std::size_t>(nx_ - 1);
  const auto cells_y = static_cast<std::size_t>(ny_ - 1);
  const auto cells_z = static_cast<std::size_t>(nz_ - 1);
  cell_list_start_.resize(cells_x * cells_y * cells_z);
  cell_lists_.clear();
  std::unordered_map<std::array<std::int32_t, 8>, std::uint32_t, TriangleSetHash> list_of_set;
  std::size_t cell = 0;
  for (int k = 0; k + 1 < nz_; ++k) {
    for (int j = 0; j + 1 < ny_; ++j) {
      for (int i = 0; i + 1 < nx_; ++i, ++cell) {
        // Sorted, distinct, padded with -1: the key of the cell's set.
        std::array<std::int32_t, 8> set{};
        set.fill(-1);
        std::size_t count = 0;
        for (int corner = 0; corner < 8; ++corner) {
          const int t =
              closest[g.index(i + (corner & 1), j + ((corner >> 1) & 1), k + ((corner >> 2) & 1))];
          bool present = t < 0;
          for (std::size_t s = 0; s < count; ++s) {
            present = present || set[s] == t;
          }
          if (present) {
            continue;
          }
          std::size_t at = count++;
          for (; at > 0 && set[at - 1] > t; --at) {
            set[at] = set[at - 1];
          }
          set[at] = t;
        }
        const auto [entry, added] =
            list_of_set.try_emplace(set, static_cast<std::uint32_t>(cell_lists_.size()));
        if (added) {
          cell_lists_.push_back(static_cast<std::int32_t>(count));
          cell_lists_.insert(cell_lists_.end(), set.begin(),
                             set.begin() + static_cast<std::ptrdiff_t>(count));
        }
        cell_list_start_[cell] = entry->second;
      }
    }
  }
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
  // Inside the grid: (p - origin) / h >= 0, so the casts truncate toward
  // the cell's low corner; the min keeps points on the far faces in the last cell.
  const Vector3 cell = (p_Object - origin_) / cell_size_m_;
  const auto i = static_cast<std::size_t>(std::min(static_cast<int>(cell.x()), nx_ - 2));
  const auto j = static_cast<std::size_t>(std::min(static_cast<int>(cell.y()), ny_ - 2));
  const auto k = static_cast<std::size_t>(std::min(static_cast<int>(cell.z()), nz_ - 2));
  const auto cells_x = static_cast<std::size_t>(nx_ - 1);
  const auto cells_y = static_cast<std::size_t>(ny_ - 1);
  const std::int32_t* list = cell_lists_.data() + cell_list_start_[(k * cells_y + j) * cells_x + i];
  const std::int32_t count = list[0];
  double best_squared = std::numeric_limits<double>::infinity();
  Vector3 best_point = p_Object;
  std::int32_t best_triangle = -1;
  TriangleFeature best_feature = TriangleFeature::face;
  for (std::int32_t n = 1; n <= count; ++n) {
    const std::int32_t t = list[n];
    TriangleFeature feature{};
    const Vector3 q = closest_point_on(triangles_[static_cast<std::size_t>(t)], p_Object, feature);
    const double squared = (q - p_Object).squaredNorm();
    if (squared < best_squared) {
      best_squared = squared;
      best_point = q;
      best_triangle = t;
      best_feature = feature;
    }
  }
  if (best_triangle < 0) {
    return {std::numeric_limits<double>::infinity(), Vector3::UnitZ(), p_Object};
  }
  const auto& normals = pseudo_normals_[static_cast<std::size_t>(best_triangle)];
  const double unsigned_distance = std::sqrt(best_squared);
  const Vector3 offset = p_Object - best_point;
  const bool inside = offset.dot(normals[static_cast<std::size_t>(best_feature)]) < 0.0;
  const Vector3 normal = unsigned_distance > 1e-12
                             ? Vector3((inside ? -offset : offset) / unsigned_distance)
                             : normals[static_cast<std::size_t>(TriangleFeature::face)];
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
