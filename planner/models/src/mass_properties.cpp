// Polyhedral mass properties via the divergence theorem, written out with the
// subexpression form of Eberly ("Polyhedral Mass Properties (Revisited)").
#include "planner/models/mass_properties.hpp"

#include <cmath>

namespace planner::models {
namespace {

void subexpressions(double w0, double w1, double w2, double& f1, double& f2, double& f3, double& g0,
                    double& g1, double& g2) {
  const double temp0 = w0 + w1;
  f1 = temp0 + w2;
  const double temp1 = w0 * w0;
  const double temp2 = temp1 + w1 * temp0;
  f2 = temp2 + w2 * f1;
  f3 = w0 * temp1 + w1 * temp2 + w2 * f2;
  g0 = f2 + w0 * (f1 + w0);
  g1 = f2 + w1 * (f1 + w1);
  g2 = f2 + w2 * (f1 + w2);
}

}  // namespace

MassProperties compute_mass_properties(const TriangleMesh& mesh) {
  // Integrals of 1, x, y, z, x^2, y^2, z^2, xy, yz, zx over the solid.
  double integral[10] = {};
  for (const auto& triangle : mesh.triangles) {
    const Vector3& p0 = mesh.vertices_m[triangle[0]];
    const Vector3& p1 = mesh.vertices_m[triangle[1]];
    const Vector3& p2 = mesh.vertices_m[triangle[2]];
    const Vector3 d = (p1 - p0).cross(p2 - p0);
    double f1x, f2x, f3x, g0x, g1x, g2x;
    double f1y, f2y, f3y, g0y, g1y, g2y;
    double f1z, f2z, f3z, g0z, g1z, g2z;
    subexpressions(p0.x(), p1.x(), p2.x(), f1x, f2x, f3x, g0x, g1x, g2x);
    subexpressions(p0.y(), p1.y(), p2.y(), f1y, f2y, f3y, g0y, g1y, g2y);
    subexpressions(p0.z(), p1.z(), p2.z(), f1z, f2z, f3z, g0z, g1z, g2z);
    integral[0] += d.x() * f1x;
    integral[1] += d.x() * f2x;
    integral[2] += d.y() * f2y;
    integral[3] += d.z() * f2z;
    integral[4] += d.x() * f3x;
    integral[5] += d.y() * f3y;
    integral[6] += d.z() * f3z;
    integral[7] += d.x() * (p0.y() * g0x + p1.y() * g1x + p2.y() * g2x);
    integral[8] += d.y() * (p0.z() * g0y + p1.z() * g1y + p2.z() * g2y);
    integral[9] += d.z() * (p0.x() * g0z + p1.x() * g1z + p2.x() * g2z);
  }
  const double scale[10] = {1.0 / 6,  1.0 / 24, 1.0 / 24,  1.0 / 24,  1.0 / 60,
                            1.0 / 60, 1.0 / 60, 1.0 / 120, 1.0 / 120, 1.0 / 120};
  for (int k = 0; k < 10; ++k) {
    integral[k] *= scale[k];
  }
  MassProperties properties;
  properties.volume_m3 = integral[0];
  properties.exact = check_topology(mesh).consistently_oriented;
  if (std::abs(integral[0]) < 1e-15) {
    return properties;  // flat or empty: no meaningful centre of mass
  }
  const double volume = integral[0];
  const Vector3 c(integral[1] / volume, integral[2] / volume, integral[3] / volume);
  properties.center_of_mass_m = c;
  Matrix3 inertia;
  inertia(0, 0) = integral[5] + integral[6] - volume * (c.y() * c.y() + c.z() * c.z());
  inertia(1, 1) = integral[4] + integral[6] - volume * (c.z() * c.z() + c.x() * c.x());
  inertia(2, 2) = integral[4] + integral[5] - volume * (c.x() * c.x() + c.y() * c.y());
  inertia(0, 1) = inertia(1, 0) = -(integral[7] - volume * c.x() * c.y());
  inertia(1, 2) = inertia(2, 1) = -(integral[8] - volume * c.y() * c.z());
  inertia(0, 2) = inertia(2, 0) = -(integral[9] - volume * c.z() * c.x());
  properties.inertia_per_density_m5 = inertia;
  return properties;
}

double max_radius_m(const TriangleMesh& mesh, const Vector3& center_m) {
  double radius = 0.0;
  for (const auto& vertex : mesh.vertices_m) {
    radius = std::max(radius, (vertex - center_m).norm());
  }
  return radius;
}

}  // namespace planner::models
