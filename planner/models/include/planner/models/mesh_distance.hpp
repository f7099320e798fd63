// Exact point-to-mesh distance by brute force over every triangle: the
// reference the signed-distance field is built from and tested against.
// O(triangles) per query, so for set-up and tests, not for inner loops.
#pragma once

#include "planner/models/triangle_mesh.hpp"

namespace planner::models {

// Which part of a triangle a closest point lies on.
enum class TriangleFeature : std::uint8_t {
  vertex_a,
  vertex_b,
  vertex_c,
  edge_ab,
  edge_bc,
  edge_ca,
  face
};

// Closest point of triangle abc to p (Ericson, Real-Time Collision Detection §5.1.5).
Vector3 closest_point_on_triangle(const Vector3& p, const Vector3& a, const Vector3& b,
                                  const Vector3& c, TriangleFeature& feature) noexcept;
inline Vector3 closest_point_on_triangle(const Vector3& p, const Vector3& a, const Vector3& b,
                                         const Vector3& c) noexcept {
  TriangleFeature feature{};
  return closest_point_on_triangle(p, a, b, c, feature);
}

// Generalised winding number (sum of signed solid angles / 4 pi): 1 inside a
// closed outward-oriented shell, 0 outside, 2 where two shells overlap.
double winding_number(const TriangleMesh& mesh, const Vector3& p);

struct MeshDistance {
  double signed_distance_m = 0.0;  // negative inside (winding number > 0.5)
  Vector3 closest_point_m = Vector3::Zero();
  std::size_t triangle = 0;
};

MeshDistance exact_signed_distance(const TriangleMesh& mesh, const Vector3& p);

}  // namespace planner::models
