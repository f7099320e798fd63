// Surface sampling of link collision shapes (see link_surface_samples.hpp).
#include "planner/closing/link_surface_samples.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace planner::closing {

namespace {

using models::CollisionShape;

int divisions(double length_m, double spacing_m) {
  return std::max(1, static_cast<int>(std::ceil(length_m / spacing_m)));
}

void sample_box(const Vector3& size_m, double spacing_m, std::vector<Vector3>& out) {
  const Vector3 half = 0.5 * size_m;
  // A grid on every face, edges and corners included.
  for (int axis = 0; axis < 3; ++axis) {
    const int u_axis = (axis + 1) % 3;
    const int v_axis = (axis + 2) % 3;
    const int nu = divisions(size_m[u_axis], spacing_m);
    const int nv = divisions(size_m[v_axis], spacing_m);
    for (int side = -1; side <= 1; side += 2) {
      for (int i = 0; i <= nu; ++i) {
        for (int j = 0; j <= nv; ++j) {
          Vector3 p;
          p[axis] = side * half[axis];
          p[u_axis] = -half[u_axis] + size_m[u_axis] * i / nu;
          p[v_axis] = -half[v_axis] + size_m[v_axis] * j / nv;
          out.push_back(p);
        }
      }
    }
  }
}

void sample_sphere_cap(double radius_m, double center_z_m, int hemisphere, double spacing_m,
                       std::vector<Vector3>& out) {
  // Fibonacci points on a sphere (hemisphere 0) or one half of it (+1 / -1).
  const double area = 4.0 * M_PI * radius_m * radius_m;
  const int count = std::max(8, static_cast<int>(area / (spacing_m * spacing_m)));
  const double golden = M_PI * (3.0 - std::sqrt(5.0));
  for (int i = 0; i < count; ++i) {
    const double z = 1.0 - 2.0 * (i + 0.5) / count;
    if (hemisphere * z < 0.0) {
      continue;
    }
    const double r = std::sqrt(std::max(0.0, 1.0 - z * z));
    const double phi = golden * i;
    out.emplace_back(radius_m * r * std::cos(phi), radius_m * r * std::sin(phi),
                     center_z_m + radius_m * z);
  }
}

void sample_cylinder_side(double radius_m, double length_m, double spacing_m,
                          std::vector<Vector3>& out) {
  const int around = std::max(8, divisions(2.0 * M_PI * radius_m, spacing_m));
  const int along = divisions(length_m, spacing_m);
  for (int k = 0; k <= along; ++k) {
    const double z = -0.5 * length_m + length_m * k / along;
    for (int i = 0; i < around; ++i) {
      const double angle = 2.0 * M_PI * i / around;
      out.emplace_back(radius_m * std::cos(angle), radius_m * std::sin(angle), z);
    }
  }
}

void sample_disc(double radius_m, double z_m, double spacing_m, std::vector<Vector3>& out) {
  const int rings = divisions(radius_m, spacing_m);
  out.emplace_back(0.0, 0.0, z_m);
  for (int ring = 1; ring <= rings; ++ring) {
    const double r = radius_m * ring / rings;
    const int around = std::max(6, divisions(2.0 * M_PI * r, spacing_m));
    for (int i = 0; i < around; ++i) {
      const double angle = 2.0 * M_PI * i / around;
      out.emplace_back(r * std::cos(angle), r * std::sin(angle), z_m);
    }
  }
}

void sample_mesh(const models::TriangleMesh& mesh, double spacing_m, std::vector<Vector3>& out) {
  out.insert(out.end(), mesh.vertices_m.begin(), mesh.vertices_m.end());
  // Large triangles get interior points too, on a barycentric grid.
  for (const auto& triangle : mesh.triangles) {
    const Vector3& a = mesh.vertices_m[triangle[0]];
    const Vector3& b = mesh.vertices_m[triangle[1]];
    const Vector3& c = mesh.vertices_m[triangle[2]];
    const double longest = std::max({(b - a).norm(), (c - b).norm(), (a - c).norm()});
    const int n = divisions(longest, spacing_m);
    for (int i = 1; i < n; ++i) {
      for (int j = 1; i + j < n; ++j) {
        out.push_back(a + (b - a) * (static_cast<double>(i) / n) +
                      (c - a) * (static_cast<double>(j) / n));
      }
    }
  }
}

void sample_shape(const CollisionShape& shape, double spacing_m, std::vector<Vector3>& out_Link) {
  std::vector<Vector3> points_Shape;
  switch (shape.type) {
    case CollisionShape::Type::box:
      sample_box(shape.box_size_m, spacing_m, points_Shape);
      break;
    case CollisionShape::Type::sphere:
      sample_sphere_cap(shape.radius_m, 0.0, 0, spacing_m, points_Shape);
      break;
    case CollisionShape::Type::cylinder:
      sample_cylinder_side(shape.radius_m, shape.length_m, spacing_m, points_Shape);
      sample_disc(shape.radius_m, 0.5 * shape.length_m, spacing_m, points_Shape);
      sample_disc(shape.radius_m, -0.5 * shape.length_m, spacing_m, points_Shape);
      break;
    case CollisionShape::Type::capsule:
      sample_cylinder_side(shape.radius_m, shape.length_m, spacing_m, points_Shape);
      sample_sphere_cap(shape.radius_m, 0.5 * shape.length_m, +1, spacing_m, points_Shape);
      sample_sphere_cap(shape.radius_m, -0.5 * shape.length_m, -1, spacing_m, points_Shape);
      break;
    case CollisionShape::Type::mesh:
      if (shape.mesh) {
        sample_mesh(*shape.mesh, spacing_m, points_Shape);
      }
      break;
  }
  for (const Vector3& p_Shape : points_Shape) {
    out_Link.push_back(shape.X_LinkShape * p_Shape);
  }
}

// The sphere around points[begin, end): centre of their box, radius to the
// farthest plus the half-spacing bulge.
SampleCluster bounding_cluster(const std::vector<Vector3>& points, std::size_t begin,
                               std::size_t end, double half_spacing_m) {
  SampleCluster cluster;
  cluster.begin = begin;
  cluster.end = end;
  Vector3 low = points[begin];
  Vector3 high = points[begin];
  for (std::size_t i = begin; i < end; ++i) {
    low = low.cwiseMin(points[i]);
    high = high.cwiseMax(points[i]);
  }
  cluster.center_Link = 0.5 * (low + high);
  for (std::size_t i = begin; i < end; ++i) {
    cluster.radius_m = std::max(cluster.radius_m, (points[i] - cluster.center_Link).norm());
  }
  cluster.radius_m += half_spacing_m;
  return cluster;
}

// Reorders points[begin, end) into clusters of at most max_points by median
// splits along the longest box extent (depth bounded by log2 of the count).
void split_into_clusters(std::vector<Vector3>& points, std::size_t begin, std::size_t end,
                         std::size_t max_points, double half_spacing_m,
                         std::vector<SampleCluster>& out) {
  const SampleCluster whole = bounding_cluster(points, begin, end, half_spacing_m);
  if (end - begin <= max_points) {
    out.push_back(whole);
    return;
  }
  Vector3 low = points[begin];
  Vector3 high = points[begin];
  for (std::size_t i = begin; i < end; ++i) {
    low = low.cwiseMin(points[i]);
    high = high.cwiseMax(points[i]);
  }
  Eigen::Index axis = 0;
  (high - low).maxCoeff(&axis);
  const std::size_t middle = begin + (end - begin) / 2;
  const auto first = points.begin() + static_cast<std::ptrdiff_t>(begin);
  std::nth_element(first, points.begin() + static_cast<std::ptrdiff_t>(middle),
                   points.begin() + static_cast<std::ptrdiff_t>(end),
                   [axis](const Vector3& a, const Vector3& b) { return a[axis] < b[axis]; });
  split_into_clusters(points, begin, middle, max_points, half_spacing_m, out);
  split_into_clusters(points, middle, end, max_points, half_spacing_m, out);
}

}  // namespace

LinkSurfaceSamples::LinkSurfaceSamples(const models::HandModel& hand, double spacing_m,
                                       std::size_t max_points_per_link,
                                       std::size_t max_points_per_cluster) {
  if (!(spacing_m > 0.0) || max_points_per_link < 8 || max_points_per_cluster < 1) {
    throw std::invalid_argument(
        "LinkSurfaceSamples: spacing must be > 0, max points >= 8, cluster size >= 1");
  }
  links_.resize(hand.link_count());
  for (std::size_t i = 0; i < hand.link_count(); ++i) {
    const auto& shapes = hand.links()[i].shapes;
    if (shapes.empty()) {
      continue;
    }
    std::vector<Vector3> points;
    // Coarsen until the link fits its budget (bounded: spacing doubles).
    for (double spacing = spacing_m;; spacing *= 1.5) {
      points.clear();
      for (const CollisionShape& shape : shapes) {
        sample_shape(shape, spacing, points);
      }
      if (points.size() <= max_points_per_link || spacing > 1.0) {
        break;
      }
    }
    LinkSamples& link = links_[i];
    Vector3 low = points.front();
    Vector3 high = points.front();
    for (const Vector3& p : points) {
      low = low.cwiseMin(p);
      high = high.cwiseMax(p);
    }
    link.center_Link = 0.5 * (low + high);
    for (const Vector3& p : points) {
      link.radius_m = std::max(link.radius_m, (p - link.center_Link).norm());
    }
    // Curved surfaces bulge between samples by less than half a spacing.
    link.radius_m += 0.5 * spacing_m;
    split_into_clusters(points, 0, points.size(), max_points_per_cluster, 0.5 * spacing_m,
                        link.clusters);
    link.points_Link = std::move(points);
  }
}

std::size_t LinkSurfaceSamples::total_points() const noexcept {
  std::size_t total = 0;
  for (const LinkSamples& link : links_) {
    total += link.points_Link.size();
  }
  return total;
}

}  // namespace planner::closing
