// Object construction from a mesh.
#include "planner/models/object_model.hpp"

#include "planner/models/mesh_loader.hpp"

namespace planner::models {

ObjectModel make_object(std::string name, TriangleMesh mesh) {
  validate_mesh(mesh, name);
  ObjectModel object;
  object.name = std::move(name);
  object.mesh = std::move(mesh);
  object.mass = compute_mass_properties(object.mesh);
  if (!object.mass.exact) {
    const MeshTopology topology = check_topology(object.mesh);
    object.warnings.push_back(
        object.name + ": mesh is not a closed, consistently oriented surface (" +
        std::to_string(topology.boundary_edges) + " boundary edges, " +
        std::to_string(topology.non_manifold_edges) +
        " non-manifold edges): volume, centre of mass and inertia are a best effort");
  }
  if (object.mass.volume_m3 <= 0.0) {
    // An open or inside-out mesh: fall back to the vertex centroid so the
    // max radius and wrench centre stay meaningful.
    Vector3 centroid = Vector3::Zero();
    for (const auto& vertex : object.mesh.vertices_m) {
      centroid += vertex;
    }
    object.mass.center_of_mass_m = centroid / static_cast<double>(object.mesh.vertices_m.size());
    object.warnings.push_back(object.name +
                              ": non-positive volume; centre of mass set to the vertex centroid");
  }
  object.max_radius_m = max_radius_m(object.mesh, object.mass.center_of_mass_m);
  // Graspable objects are centimetres to a metre across; a mesh tens of
  // metres across was almost certainly written in millimetres.
  const Aabb box = bounds(object.mesh);
  const double extent_m = (box.max - box.min).maxCoeff();
  if (extent_m > 5.0 || extent_m < 0.002) {
    object.warnings.push_back(object.name + ": mesh is " + std::to_string(extent_m) +
                              " m across; coordinates are read as metres (wrong units? use the "
                              "scale option, 0.001 for millimetres)");
  }
  return object;
}

ObjectModel load_object(const std::string& path, double scale) {
  return make_object(path, load_mesh(path, scale));
}

}  // namespace planner::models
