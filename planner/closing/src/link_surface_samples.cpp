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

// Each sampler appends points (shape frame) and returns their covering
// radius: every point of the sampled surface is within it of a sample.

double sample_box(const Vector3& size_m, double spacing_m, std::vector<Vector3>& out) {
  const Vector3 half = 0.5 * size_m;
  double cover_m = 0.0;
  // A grid on every face, edges and corners included: a face point is within
  // half a cell diagonal of a grid node.
  for (int axis = 0; axis < 3; ++axis) {
    const int u_axis = (axis + 1) % 3;
    const int v_axis = (axis + 2) % 3;
    const int nu = divisions(size_m[u_axis], spacing_m);
    const int nv = divisions(size_m[v_axis], spacing_m);
    cover_m = std::max(cover_m, 0.5 * std::hypot(size_m[u_axis] / nu, size_m[v_axis] / nv));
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
  return cover_m;
}

double sample_sphere_cap(double radius_m, double center_z_m, int hemisphere, double spacing_m,
                         std::vector<Vector3>& out) {
  // Rings of latitude, poles and equator included, on a sphere (hemisphere
  // 0) or one half of it (+1 / -1). A surface point is within half a ring
  // step of a ring along its meridian, then within half a point step along
  // that ring: both arcs, summed, bound the distance.
  const int rings = 2 * divisions(0.5 * M_PI * radius_m, spacing_m);
  const double ring_step_rad = M_PI / rings;
  double cover_m = 0.0;
  for (int k = 0; k <= rings; ++k) {
    const double polar_rad = ring_step_rad * k;
    const double z = std::cos(polar_rad);
    if ((hemisphere > 0 && 2 * k > rings) || (hemisphere < 0 && 2 * k < rings)) {
      continue;
    }
    const double ring_radius_m = radius_m * std::sin(polar_rad);
    const int around =
        k == 0 || k == rings ? 1 : std::max(3, divisions(2.0 * M_PI * ring_radius_m, spacing_m));
    cover_m = std::max(cover_m, 0.5 * radius_m * ring_step_rad + ring_radius_m * M_PI / around);
    for (int i = 0; i < around; ++i) {
      const double angle = 2.0 * M_PI * i / around;
      out.emplace_back(ring_radius_m * std::cos(angle), ring_radius_m * std::sin(angle),
                       center_z_m + radius_m * z);
    }
  }
  return cover_m;
}

double sample_cylinder_side(double radius_m, double length_m, double spacing_m,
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
  // Half an angular step (as a chord) around, half a step along.
  return std::hypot(2.0 * radius_m * std::sin(0.5 * M_PI / around), 0.5 * length_m / along);
}

double sample_disc(double radius_m, double z_m, double spacing_m, std::vector<Vector3>& out) {
  const int rings = divisions(radius_m, spacing_m);
  const double ring_step_m = radius_m / rings;
  out.emplace_back(0.0, 0.0, z_m);
  // A point at radius rho is within half a ring step of ring k (the centre
  // for k = 0); at angle d from a ring point its squared distance is
  // (rho - r)^2 + 4 rho r sin^2(d / 2).
  double cover_m = 0.5 * ring_step_m;
  for (int ring = 1; ring <= rings; ++ring) {
    const double r = radius_m * ring / rings;
    const int around = std::max(6, divisions(2.0 * M_PI * r, spacing_m));
    const double rho_max_m = std::min(r + 0.5 * ring_step_m, radius_m);
    const double half_angle_sin = std::sin(0.5 * M_PI / around);
    cover_m = std::max(cover_m, std::sqrt(0.25 * ring_step_m * ring_step_m +
                                          4.0 * rho_max_m * r * half_angle_sin * half_angle_sin));
    for (int i = 0; i < around; ++i) {
      const double angle = 2.0 * M_PI * i / around;
      out.emplace_back(r * std::cos(angle), r * std::sin(angle), z_m);
    }
  }
  return cover_m;
}

double sample_mesh(const models::TriangleMesh& mesh, double spacing_m, std::vector<Vector3>& out) {
  out.insert(out.end(), mesh.vertices_m.begin(), mesh.vertices_m.end());
  // Large triangles get a barycentric grid, edges included (the corners are
  // the vertices above). Its cells are the triangle scaled by 1/n, and a
  // point of a triangle is within longest edge / sqrt(2) of a corner (the
  // circumradius if acute, else inside the disc on the longest edge).
  double cover_m = 0.0;
  for (const auto& triangle : mesh.triangles) {
    const Vector3& a = mesh.vertices_m[triangle[0]];
    const Vector3& b = mesh.vertices_m[triangle[1]];
    const Vector3& c = mesh.vertices_m[triangle[2]];
    const double longest = std::max({(b - a).norm(), (c - b).norm(), (a - c).norm()});
    const int n = divisions(longest, spacing_m);
    cover_m = std::max(cover_m, longest / (n * std::sqrt(2.0)));
    for (int i = 0; i <= n; ++i) {
      for (int j = 0; i + j <= n; ++j) {
        if (i == n || j == n || (i == 0 && j == 0)) {
          continue;  // a corner
        }
        out.push_back(a + (b - a) * (static_cast<double>(i) / n) +
                      (c - a) * (static_cast<double>(j) / n));
      }
    }
  }
  return cover_m;
}

// A sample in the link frame with the covering radius of its shape's samples.
struct SurfaceSample {
  Vector3 p_Link;
  double cover_m;
};

void sample_shape(const CollisionShape& shape, double spacing_m,
                  std::vector<SurfaceSample>& out_Link) {
  std::vector<Vector3> points_Shape;
  double cover_m = 0.0;
  switch (shape.type) {
    case CollisionShape::Type::box:
      cover_m = sample_box(shape.box_size_m, spacing_m, points_Shape);
      break;
    case CollisionShape::Type::sphere:
      cover_m = sample_sphere_cap(shape.radius_m, 0.0, 0, spacing_m, points_Shape);
      break;
    case CollisionShape::Type::cylinder:
      cover_m =
          std::max({sample_cylinder_side(shape.radius_m, shape.length_m, spacing_m, points_Shape),
                    sample_disc(shape.radius_m, 0.5 * shape.length_m, spacing_m, points_Shape),
                    sample_disc(shape.radius_m, -0.5 * shape.length_m, spacing_m, points_Shape)});
      break;
    case CollisionShape::Type::capsule:
      cover_m = std::max(
          {sample_cylinder_side(shape.radius_m, shape.length_m, spacing_m, points_Shape),
           sample_sphere_cap(shape.radius_m, 0.5 * shape.length_m, +1, spacing_m, points_Shape),
           sample_sphere_cap(shape.radius_m, -0.5 * shape.length_m, -1, spacing_m, points_Shape)});
      break;
    case CollisionShape::Type::mesh:
      if (shape.mesh) {
        cover_m = sample_mesh(*shape.mesh, spacing_m, points_Shape);
      }
      break;
  }
  for (const Vector3& p_Shape : points_Shape) {
    out_Link.push_back({shape.X_LinkShape * p_Shape, cover_m});
  }
}

// The sphere around samples[begin, end) and the surface they cover: centre
// of their box, radius to the farthest plus the largest cover.
SampleCluster bounding_cluster(const std::vector<SurfaceSample>& samples, std::size_t begin,
                               std::size_t end) {
  SampleCluster cluster;
  cluster.begin = begin;
  cluster.end = end;
  Vector3 low = samples[begin].p_Link;
  Vector3 high = samples[begin].p_Link;
  for (std::size_t i = begin; i < end; ++i) {
    low = low.cwiseMin(samples[i].p_Link);
    high = high.cwiseMax(samples[i].p_Link);
    cluster.cover_m = std::max(cluster.cover_m, samples[i].cover_m);
  }
  cluster.center_Link = 0.5 * (low + high);
  for (std::size_t i = begin; i < end; ++i) {
    cluster.radius_m = std::max(cluster.radius_m, (samples[i].p_Link - cluster.center_Link).norm());
  }
  cluster.radius_m += cluster.cover_m;
  return cluster;
}

// Reorders samples[begin, end) into clusters of at most max_points by median
// splits along the longest box extent (depth bounded by log2 of the count).
void split_into_clusters(std::vector<SurfaceSample>& samples, std::size_t begin, std::size_t end,
                         std::size_t max_points, std::vector<SampleCluster>& out) {
  const SampleCluster whole = bounding_cluster(samples, begin, end);
  if (end - begin <= max_points) {
    out.push_back(whole);
    return;
  }
  Vector3 low = samples[begin].p_Link;
  Vector3 high = samples[begin].p_Link;
  for (std::size_t i = begin; i < end; ++i) {
    low = low.cwiseMin(samples[i].p_Link);
    high = high.cwiseMax(samples[i].p_Link);
  }
  Eigen::Index axis = 0;
  (high - low).maxCoeff(&axis);
  const std::size_t middle = begin + (end - begin) / 2;
  const auto first = samples.begin() + static_cast<std::ptrdiff_t>(begin);
  std::nth_element(first, samples.begin() + static_cast<std::ptrdiff_t>(middle),
                   samples.begin() + static_cast<std::ptrdiff_t>(end),
                   [axis](const SurfaceSample& a, const SurfaceSample& b) {
                     return a.p_Link[axis] < b.p_Link[axis];
                   });
  split_into_clusters(samples, begin, middle, max_points, out);
  split_into_clusters(samples, middle, end, max_points, out);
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
    std::vector<SurfaceSample> samples;
    LinkSamples& link = links_[i];
    // Coarsen until the link fits its budget (bounded: the spacing grows by
    // half each time and stops past 1 m).
    for (link.spacing_m = spacing_m;; link.spacing_m *= 1.5) {
      samples.clear();
      for (const CollisionShape& shape : shapes) {
        sample_shape(shape, link.spacing_m, samples);
      }
      if (samples.size() <= max_points_per_link || link.spacing_m > 1.0) {
        break;
      }
    }
    split_into_clusters(samples, 0, samples.size(), max_points_per_cluster, link.clusters);
    const SampleCluster whole = bounding_cluster(samples, 0, samples.size());
    link.center_Link = whole.center_Link;
    link.radius_m = whole.radius_m;
    link.points_Link.reserve(samples.size());
    for (const SurfaceSample& sample : samples) {
      link.points_Link.push_back(sample.p_Link);
    }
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
