// Volume, centre of mass and inertia of a closed triangle mesh of uniform
// density, and the "max radius" that scales torques in the grasp wrench space
// (graspit-planner.md §3: largest vertex distance from the centre of mass).
#pragma once

#include "planner/models/triangle_mesh.hpp"

namespace planner::models {

struct MassProperties {
  double volume_m3 = 0.0;
  Vector3 center_of_mass_m = Vector3::Zero();
  // Inertia about the centre of mass for unit density (kg/m^3 = 1): multiply
  // by the density to get kg m^2.
  Matrix3 inertia_per_density_m5 = Matrix3::Zero();
  // False when the mesh is not closed: the figures above are then a best
  // effort (signed tetrahedra over an open surface).
  bool exact = false;
};

// Signed-tetrahedron integration (Mirtich / Eberly's polyhedral mass
// properties); exact for a closed, consistently oriented mesh.
MassProperties compute_mass_properties(const TriangleMesh& mesh);

double max_radius_m(const TriangleMesh& mesh, const Vector3& center_m);

}  // namespace planner::models
