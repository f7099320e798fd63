// Mesh checks and transforms.
#include "planner/models/triangle_mesh.hpp"

#include <map>
#include <sstream>
#include <stdexcept>

namespace planner::models {

MeshTopology check_topology(const TriangleMesh& mesh) {
  // Directed-edge counts: a closed, consistently oriented surface uses each
  // undirected edge once in each direction.
  std::map<std::pair<std::uint32_t, std::uint32_t>, int> directed;
  for (const auto& triangle : mesh.triangles) {
    for (int corner = 0; corner < 3; ++corner) {
      const std::uint32_t from = triangle[static_cast<std::size_t>(corner)];
      const std::uint32_t to = triangle[static_cast<std::size_t>((corner + 1) % 3)];
      ++directed[{from, to}];
    }
  }
  MeshTopology topology;
  bool oriented = true;
  for (const auto& [edge, count] : directed) {
    const auto reverse = directed.find({edge.second, edge.first});
    const int reverse_count = reverse == directed.end() ? 0 : reverse->second;
    if (edge.first > edge.second && reverse_count > 0) {
      continue;  // counted from the other direction
    }
    const int uses = count + reverse_count;
    if (uses == 1) {
      ++topology.boundary_edges;
    } else if (uses > 2) {
      ++topology.non_manifold_edges;
    }
    if (count != 1 || reverse_count > 1) {
      oriented = false;
    }
  }
  topology.watertight =
      !mesh.triangles.empty() && topology.boundary_edges == 0 && topology.non_manifold_edges == 0;
  topology.consistently_oriented = topology.watertight && oriented;
  return topology;
}

void validate_mesh(const TriangleMesh& mesh, const std::string& source) {
  if (mesh.triangles.empty()) {
    throw std::runtime_error(source + ": mesh has no triangles");
  }
  for (std::size_t index = 0; index < mesh.vertices_m.size(); ++index) {
    if (!mesh.vertices_m[index].allFinite()) {
      std::ostringstream message;
      message << source << ": vertex " << index << " has a non-finite coordinate (NaN or inf)";
      throw std::runtime_error(message.str());
    }
  }
  for (std::size_t index = 0; index < mesh.triangles.size(); ++index) {
    for (const std::uint32_t vertex : mesh.triangles[index]) {
      if (vertex >= mesh.vertices_m.size()) {
        std::ostringstream message;
        message << source << ": triangle " << index << " refers to vertex " << vertex
                << " but the mesh has " << mesh.vertices_m.size() << " vertices";
        throw std::runtime_error(message.str());
      }
    }
  }
}

void transform_mesh(TriangleMesh& mesh, const Pose& X_NewOld) {
  for (auto& vertex : mesh.vertices_m) {
    vertex = X_NewOld * vertex;
  }
}

void scale_mesh(TriangleMesh& mesh, double scale) {
  for (auto& vertex : mesh.vertices_m) {
    vertex *= scale;
  }
}

Aabb bounds(const TriangleMesh& mesh) {
  Aabb box;
  if (mesh.vertices_m.empty()) {
    return box;
  }
  box.min = box.max = mesh.vertices_m.front();
  for (const auto& vertex : mesh.vertices_m) {
    box.min = box.min.cwiseMin(vertex);
    box.max = box.max.cwiseMax(vertex);
  }
  return box;
}

}  // namespace planner::models
