// Tessellation of the hand's and the obstacles' shapes; see the header.
#include "planner/report/scene_geometry.hpp"

#include <cmath>
#include <numbers>
#include <utility>
#include <vector>

namespace planner::report {

namespace {

using planner::Pose;
using planner::Vector3;
using planner::models::TriangleMesh;

void add_box(const Vector3& size, const Pose& X, TriangleMesh& mesh) {
  const auto first = static_cast<std::uint32_t>(mesh.vertices_m.size());
  const Vector3 h = 0.5 * size;
  for (int i = 0; i < 8; ++i) {
    mesh.vertices_m.push_back(
        X * Vector3((i & 1) ? h.x() : -h.x(), (i & 2) ? h.y() : -h.y(), (i & 4) ? h.z() : -h.z()));
  }
  const std::uint32_t quads[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4},
                                     {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  for (const auto& q : quads) {
    mesh.triangles.push_back({first + q[0], first + q[1], first + q[2]});
    mesh.triangles.push_back({first + q[0], first + q[2], first + q[3]});
  }
}

// A capsule (caps of radius r at z = +-length/2), a cylinder (flat caps) or a
// sphere (length 0, caps only), tessellated in rings.
void add_round_shape(double radius, double length, bool flat_caps, const Pose& X,
                     TriangleMesh& mesh) {
  constexpr int kSides = 16;
  constexpr int kCapRings = 4;
  std::vector<std::pair<double, double>> rings;  // (z, ring radius)
  if (flat_caps) {
    rings = {
        {-0.5 * length, 0.0}, {-0.5 * length, radius}, {0.5 * length, radius}, {0.5 * length, 0.0}};
  } else {
    for (int i = 0; i <= kCapRings; ++i) {
      const double a = -0.5 * std::numbers::pi + 0.5 * std::numbers::pi * i / kCapRings;
      rings.emplace_back(-0.5 * length + radius * std::sin(a), radius * std::cos(a));
    }
    for (int i = 0; i <= kCapRings; ++i) {
      const double a = 0.5 * std::numbers::pi * i / kCapRings;
      rings.emplace_back(0.5 * length + radius * std::sin(a), radius * std::cos(a));
    }
  }
  const auto first = static_cast<std::uint32_t>(mesh.vertices_m.size());
  for (const auto& [z, r] : rings) {
    for (int s = 0; s < kSides; ++s) {
      const double a = 2.0 * std::numbers::pi * s / kSides;
      mesh.vertices_m.push_back(X * Vector3(r * std::cos(a), r * std::sin(a), z));
    }
  }
  for (std::uint32_t ring = 0; ring + 1 < rings.size(); ++ring) {
    for (std::uint32_t s = 0; s < kSides; ++s) {
      const std::uint32_t a = first + ring * kSides + s;
      const std::uint32_t b = first + ring * kSides + (s + 1) % kSides;
      mesh.triangles.push_back({a, b, b + kSides});
      mesh.triangles.push_back({a, b + kSides, a + kSides});
    }
  }
}

void add_shape(const planner::models::CollisionShape& s, TriangleMesh& mesh) {
  using Type = planner::models::CollisionShape::Type;
  switch (s.type) {
    case Type::box:
      add_box(s.box_size_m, s.X_LinkShape, mesh);
      break;
    case Type::sphere:
      add_round_shape(s.radius_m, 0.0, false, s.X_LinkShape, mesh);
      break;
    case Type::capsule:
      add_round_shape(s.radius_m, s.length_m, false, s.X_LinkShape, mesh);
      break;
    case Type::cylinder:
      add_round_shape(s.radius_m, s.length_m, true, s.X_LinkShape, mesh);
      break;
    case Type::mesh:
      if (s.mesh) {
        const auto first = static_cast<std::uint32_t>(mesh.vertices_m.size());
        for (const Vector3& p : s.mesh->vertices_m) {
          mesh.vertices_m.push_back(s.X_LinkShape * p);
        }
        for (const auto& t : s.mesh->triangles) {
          mesh.triangles.push_back({first + t[0], first + t[1], first + t[2]});
        }
      }
      break;
  }
}

}  // namespace

TriangleMesh link_triangles(const planner::models::Link& link) {
  TriangleMesh mesh;
  for (const auto& shape : link.shapes) {
    add_shape(shape, mesh);
  }
  return mesh;
}

TriangleMesh obstacle_triangles(const planner::models::Obstacle& obstacle) {
  TriangleMesh mesh;
  if (obstacle.shape == planner::models::Obstacle::Shape::box) {
    add_box(obstacle.box_size_m, obstacle.X_ObjectObstacle, mesh);
  } else {
    add_round_shape(obstacle.radius_m, obstacle.height_m, true, obstacle.X_ObjectObstacle, mesh);
  }
  return mesh;
}

TriangleMesh transformed(const TriangleMesh& mesh, const Pose& X) {
  TriangleMesh out = mesh;
  for (Vector3& v : out.vertices_m) {
    v = X * v;
  }
  return out;
}

}  // namespace planner::report
