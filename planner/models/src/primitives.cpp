// Primitive meshes. Curved solids are lathe profiles or parametric grids, so
// every primitive is closed and outward-oriented by construction.
#include "planner/models/primitives.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>

namespace planner::models {
namespace {

std::uint32_t index_of(std::size_t value) {
  return static_cast<std::uint32_t>(value);
}

void require_positive(double value, const char* what) {
  if (!(value > 0.0) || !std::isfinite(value)) {
    throw std::invalid_argument(std::string("primitive: ") + what + " must be positive and finite");
  }
}

}  // namespace

TriangleMesh make_box(const Vector3& size_m) {
  require_positive(size_m.minCoeff(), "box size");
  TriangleMesh mesh;
  const Vector3 half = size_m / 2.0;
  for (int corner = 0; corner < 8; ++corner) {
    mesh.vertices_m.emplace_back((corner & 1) ? half.x() : -half.x(),
                                 (corner & 2) ? half.y() : -half.y(),
                                 (corner & 4) ? half.z() : -half.z());
  }
  // Two triangles per face, counter-clockwise seen from outside.
  mesh.triangles = {{0, 2, 1}, {1, 2, 3}, {4, 5, 6}, {5, 7, 6}, {0, 1, 4}, {1, 5, 4},
                    {2, 6, 3}, {3, 6, 7}, {0, 4, 2}, {2, 4, 6}, {1, 3, 5}, {3, 7, 5}};
  return mesh;
}

TriangleMesh make_lathe(const std::vector<std::pair<double, double>>& profile_r_z, int segments) {
  if (profile_r_z.size() < 3 || profile_r_z.front().first != 0.0 ||
      profile_r_z.back().first != 0.0 || segments < 3) {
    throw std::invalid_argument("lathe: profile needs >= 3 points starting and ending on the axis");
  }
  TriangleMesh mesh;
  const std::size_t rings = profile_r_z.size() - 2;  // interior profile points
  const auto segment_count = static_cast<std::size_t>(segments);
  mesh.vertices_m.emplace_back(0.0, 0.0, profile_r_z.front().second);
  for (std::size_t ring = 0; ring < rings; ++ring) {
    const auto [radius, z] = profile_r_z[ring + 1];
    for (std::size_t segment = 0; segment < segment_count; ++segment) {
      const double angle =
          2.0 * std::numbers::pi * static_cast<double>(segment) / static_cast<double>(segments);
      mesh.vertices_m.emplace_back(radius * std::cos(angle), radius * std::sin(angle), z);
    }
  }
  const std::size_t top = mesh.vertices_m.size();
  mesh.vertices_m.emplace_back(0.0, 0.0, profile_r_z.back().second);
  auto ring_vertex = [&](std::size_t ring, std::size_t segment) {
    return index_of(1 + ring * segment_count + segment % segment_count);
  };
  // The profile goes bottom to top, so with the angle increasing
  // counter-clockwise about +z these windings face outwards.
  for (std::size_t segment = 0; segment < segment_count; ++segment) {
    mesh.triangles.push_back({0, ring_vertex(0, segment + 1), ring_vertex(0, segment)});
    for (std::size_t ring = 0; ring + 1 < rings; ++ring) {
      const auto a = ring_vertex(ring, segment);
      const auto b = ring_vertex(ring, segment + 1);
      const auto c = ring_vertex(ring + 1, segment);
      const auto d = ring_vertex(ring + 1, segment + 1);
      mesh.triangles.push_back({a, b, d});
      mesh.triangles.push_back({a, d, c});
    }
    mesh.triangles.push_back(
        {index_of(top), ring_vertex(rings - 1, segment), ring_vertex(rings - 1, segment + 1)});
  }
  return mesh;
}

TriangleMesh make_sphere(double radius_m, int segments, int rings) {
  require_positive(radius_m, "sphere radius");
  std::vector<std::pair<double, double>> profile;
  for (int ring = 0; ring <= rings; ++ring) {
    const double polar = std::numbers::pi * (1.0 - static_cast<double>(ring) / rings);
    profile.emplace_back(ring == 0 || ring == rings ? 0.0 : radius_m * std::sin(polar),
                         radius_m * std::cos(polar));
  }
  return make_lathe(profile, segments);
}

TriangleMesh make_cylinder(double radius_m, double height_m, int segments) {
  require_positive(radius_m, "cylinder radius");
  require_positive(height_m, "cylinder height");
  const double half = height_m / 2.0;
  return make_lathe({{0.0, -half}, {radius_m, -half}, {radius_m, half}, {0.0, half}}, segments);
}

TriangleMesh make_capsule(double radius_m, double length_m, int segments, int cap_rings) {
  require_positive(radius_m, "capsule radius");
  require_positive(length_m, "capsule length");
  std::vector<std::pair<double, double>> profile;
  const double half = length_m / 2.0;
  for (int ring = 0; ring <= cap_rings; ++ring) {  // bottom cap, pole to equator
    const double angle = std::numbers::pi / 2.0 * static_cast<double>(ring) / cap_rings;
    profile.emplace_back(ring == 0 ? 0.0 : radius_m * std::sin(angle),
                         -half - radius_m * std::cos(angle));
  }
  for (int ring = 0; ring <= cap_rings; ++ring) {  // top cap, equator to pole
    const double angle = std::numbers::pi / 2.0 * static_cast<double>(ring) / cap_rings;
    profile.emplace_back(ring == cap_rings ? 0.0 : radius_m * std::cos(angle),
                         half + radius_m * std::sin(angle));
  }
  return make_lathe(profile, segments);
}

TriangleMesh make_cone(double radius_m, double height_m, int segments) {
  require_positive(radius_m, "cone radius");
  require_positive(height_m, "cone height");
  const double half = height_m / 2.0;
  // A tiny top ring keeps the apex a proper pole of the lathe.
  return make_lathe({{0.0, -half}, {radius_m, -half}, {0.0, half}}, segments);
}

TriangleMesh make_bowl(double outer_radius_m, double wall_m, int segments, int quarter_rings) {
  require_positive(outer_radius_m, "bowl outer radius");
  require_positive(wall_m, "bowl wall");
  if (wall_m >= outer_radius_m || quarter_rings < 1) {
    throw std::invalid_argument("primitive: bowl wall must be below its radius, rings >= 1");
  }
  const double inner_radius_m = outer_radius_m - wall_m;
  // One profile, as the mug's: up the outside, across the rim, down the
  // inside, so make_lathe's windings face out of the wall.
  std::vector<std::pair<double, double>> profile;
  for (int ring = 0; ring <= quarter_rings; ++ring) {  // outer: bottom pole to the rim
    const double angle = std::numbers::pi / 2.0 * static_cast<double>(ring) / quarter_rings;
    profile.emplace_back(ring == 0 ? 0.0 : outer_radius_m * std::sin(angle),
                         -outer_radius_m * std::cos(angle));
  }
  for (int ring = quarter_rings; ring >= 0; --ring) {  // inner: the rim down to its pole
    const double angle = std::numbers::pi / 2.0 * static_cast<double>(ring) / quarter_rings;
    profile.emplace_back(ring == 0 ? 0.0 : inner_radius_m * std::sin(angle),
                         -inner_radius_m * std::cos(angle));
  }
  // The rim's two ends sit at z = -r cos(pi/2), a rounding error off 0.
  profile[static_cast<std::size_t>(quarter_rings)].second = 0.0;
  profile[static_cast<std::size_t>(quarter_rings) + 1].second = 0.0;
  return make_lathe(profile, segments);
}

TriangleMesh make_torus(double major_radius_m, double minor_radius_m, int major_segments,
                        int minor_segments) {
  require_positive(major_radius_m, "torus major radius");
  require_positive(minor_radius_m, "torus minor radius");
  if (minor_radius_m >= major_radius_m) {
    throw std::invalid_argument("primitive: torus minor radius must be below the major radius");
  }
  TriangleMesh mesh;
  const auto major_count = static_cast<std::uint32_t>(major_segments);
  const auto minor_count = static_cast<std::uint32_t>(minor_segments);
  for (std::uint32_t i = 0; i < major_count; ++i) {
    const double u = 2.0 * std::numbers::pi * i / major_count;
    for (std::uint32_t j = 0; j < minor_count; ++j) {
      const double v = 2.0 * std::numbers::pi * j / minor_count;
      const double ring_radius = major_radius_m + minor_radius_m * std::cos(v);
      mesh.vertices_m.emplace_back(ring_radius * std::cos(u), ring_radius * std::sin(u),
                                   minor_radius_m * std::sin(v));
    }
  }
  auto vertex = [&](std::uint32_t i, std::uint32_t j) {
    return (i % major_count) * minor_count + j % minor_count;
  };
  for (std::uint32_t i = 0; i < major_count; ++i) {
    for (std::uint32_t j = 0; j < minor_count; ++j) {
      const auto a = vertex(i, j);
      const auto b = vertex(i + 1, j);
      const auto c = vertex(i, j + 1);
      const auto d = vertex(i + 1, j + 1);
      mesh.triangles.push_back({a, b, d});
      mesh.triangles.push_back({a, d, c});
    }
  }
  return mesh;
}

void append_mesh(TriangleMesh& mesh, const TriangleMesh& part) {
  const auto offset = index_of(mesh.vertices_m.size());
  mesh.vertices_m.insert(mesh.vertices_m.end(), part.vertices_m.begin(), part.vertices_m.end());
  for (const auto& triangle : part.triangles) {
    mesh.triangles.push_back({triangle[0] + offset, triangle[1] + offset, triangle[2] + offset});
  }
}

}  // namespace planner::models
