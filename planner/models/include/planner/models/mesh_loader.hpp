// Reads triangle meshes from OBJ, STL, OFF, PLY and Collada (.dae) files
// through Assimp. Coordinates are taken as metres, then multiplied by scale.
#pragma once

#include <string>

#include "planner/models/triangle_mesh.hpp"

namespace planner::models {

// Throws std::runtime_error naming the file: missing, unreadable, no
// triangles, non-finite coordinates. Vertices are welded, so the topology
// check sees shared edges. Collada scene transforms are applied.
TriangleMesh load_mesh(const std::string& path, double scale = 1.0);

}  // namespace planner::models
