// Built-in primitive solids generated as closed, outward-oriented triangle
// meshes, centred on their own frame (axis of symmetry along z).
#pragma once

#include <utility>
#include <vector>

#include "planner/models/triangle_mesh.hpp"

namespace planner::models {

TriangleMesh make_box(const Vector3& size_m);
TriangleMesh make_sphere(double radius_m, int segments = 32, int rings = 16);
TriangleMesh make_cylinder(double radius_m, double height_m, int segments = 48);
// Total length along z is length_m + 2 radius_m.
TriangleMesh make_capsule(double radius_m, double length_m, int segments = 32, int cap_rings = 8);
// Base at z = -height/2, apex at z = +height/2.
TriangleMesh make_cone(double radius_m, double height_m, int segments = 48);
// Ring in the xy plane.
TriangleMesh make_torus(double major_radius_m, double minor_radius_m, int major_segments = 48,
                        int minor_segments = 24);

// Thick-walled hemispherical bowl, open side up: the outer and inner
// hemispheres share the centre at the frame origin, joined by a flat rim at
// z = 0; the bottom is at z = -outer_radius_m. Concave (the hollow), for
// tests and benchmarks that need a non-convex solid.
TriangleMesh make_bowl(double outer_radius_m, double wall_m, int segments = 48,
                       int quarter_rings = 16);

// Solid of revolution about z from a profile of (radius, z) points listed
// from the bottom pole to the top pole; the first and last radius must be 0.
TriangleMesh make_lathe(const std::vector<std::pair<double, double>>& profile_r_z,
                        int segments = 48);

// Appends `part` (its indices shifted); overlapping parts stay separate shells.
void append_mesh(TriangleMesh& mesh, const TriangleMesh& part);

}  // namespace planner::models
