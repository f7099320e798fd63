// Indexed triangle mesh in metres, the one geometry type shared by object
// models, primitives, loaded files, the distance field and the ODE trimesh.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "planner/core/pose.hpp"

namespace planner::models {

struct TriangleMesh {
  std::vector<Vector3> vertices_m;
  // Counter-clockwise seen from outside, so the normals point outwards.
  std::vector<std::array<std::uint32_t, 3>> triangles;
};

struct MeshTopology {
  bool watertight = false;  // every edge shared by exactly two triangles
  bool consistently_oriented = false;
  std::size_t boundary_edges = 0;  // edges used by one triangle only
  std::size_t non_manifold_edges = 0;
};

MeshTopology check_topology(const TriangleMesh& mesh);

// Throws std::runtime_error naming `source` when the mesh has no triangles,
// an index out of range or a non-finite coordinate.
void validate_mesh(const TriangleMesh& mesh, const std::string& source);

void transform_mesh(TriangleMesh& mesh, const Pose& X_NewOld);
void scale_mesh(TriangleMesh& mesh, double scale);

// Axis-aligned bounds; both zero for an empty mesh.
struct Aabb {
  Vector3 min = Vector3::Zero();
  Vector3 max = Vector3::Zero();
};
Aabb bounds(const TriangleMesh& mesh);

}  // namespace planner::models
