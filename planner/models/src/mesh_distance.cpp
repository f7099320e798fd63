// Brute-force exact distances and winding numbers.
#include "planner/models/mesh_distance.hpp"

#include <cmath>
#include <limits>
#include <numbers>

namespace planner::models {

Vector3 closest_point_on_triangle(const Vector3& p, const Vector3& a, const Vector3& b,
                                  const Vector3& c, TriangleFeature& feature) noexcept {
  const Vector3 ab = b - a;
  const Vector3 ac = c - a;
  const Vector3 ap = p - a;
  const double d1 = ab.dot(ap);
  const double d2 = ac.dot(ap);
  if (d1 <= 0.0 && d2 <= 0.0) {
    feature = TriangleFeature::vertex_a;
    return a;
  }
  const Vector3 bp = p - b;
  const double d3 = ab.dot(bp);
  const double d4 = ac.dot(bp);
  if (d3 >= 0.0 && d4 <= d3) {
    feature = TriangleFeature::vertex_b;
    return b;
  }
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0.0 && d1 >= 0.0 && d3 <= 0.0) {
    feature = TriangleFeature::edge_ab;
    return a + ab * (d1 / (d1 - d3));
  }
  const Vector3 cp = p - c;
  const double d5 = ab.dot(cp);
  const double d6 = ac.dot(cp);
  if (d6 >= 0.0 && d5 <= d6) {
    feature = TriangleFeature::vertex_c;
    return c;
  }
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0.0 && d2 >= 0.0 && d6 <= 0.0) {
    feature = TriangleFeature::edge_ca;
    return a + ac * (d2 / (d2 - d6));
  }
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0.0 && (d4 - d3) >= 0.0 && (d5 - d6) >= 0.0) {
    feature = TriangleFeature::edge_bc;
    return b + (c - b) * ((d4 - d3) / ((d4 - d3) + (d5 - d6)));
  }
  feature = TriangleFeature::face;
  const double denominator = 1.0 / (va + vb + vc);
  return a + ab * (vb * denominator) + ac * (vc * denominator);
}

double winding_number(const TriangleMesh& mesh, const Vector3& p) {
  // Van Oosterom & Strackee's solid angle of each triangle seen from p.
  double total = 0.0;
  for (const auto& triangle : mesh.triangles) {
    const Vector3 a = mesh.vertices_m[triangle[0]] - p;
    const Vector3 b = mesh.vertices_m[triangle[1]] - p;
    const Vector3 c = mesh.vertices_m[triangle[2]] - p;
    const double la = a.norm();
    const double lb = b.norm();
    const double lc = c.norm();
    const double numerator = a.dot(b.cross(c));
    const double denominator = la * lb * lc + a.dot(b) * lc + b.dot(c) * la + c.dot(a) * lb;
    total += 2.0 * std::atan2(numerator, denominator);
  }
  return total / (4.0 * std::numbers::pi);
}

MeshDistance exact_signed_distance(const TriangleMesh& mesh, const Vector3& p) {
  MeshDistance best;
  double best_squared = std::numeric_limits<double>::infinity();
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    const auto& triangle = mesh.triangles[t];
    const Vector3 q =
        closest_point_on_triangle(p, mesh.vertices_m[triangle[0]], mesh.vertices_m[triangle[1]],
                                  mesh.vertices_m[triangle[2]]);
    const double squared = (q - p).squaredNorm();
    if (squared < best_squared) {
      best_squared = squared;
      best.closest_point_m = q;
      best.triangle = t;
    }
  }
  const double distance = std::sqrt(best_squared);
  best.signed_distance_m = winding_number(mesh, p) > 0.5 ? -distance : distance;
  return best;
}

}  // namespace planner::models
