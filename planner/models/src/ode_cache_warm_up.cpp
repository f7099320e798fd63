// Pre-grows ODE's per-thread trimesh caches (see ode_cache_warm_up.hpp).
#include "planner/models/ode_cache_warm_up.hpp"

#include <ode/ode.h>

#include <array>
#include <vector>

#include "planner/models/ode_thread.hpp"
#include "planner/models/primitives.hpp"

namespace planner::models {

void warm_up_ode_trimesh_caches(const TriangleMesh& mesh) {
  if (mesh.triangles.empty()) {
    return;
  }
  std::vector<dReal> vertices;
  vertices.reserve(mesh.vertices_m.size() * 3);
  for (const Vector3& vertex : mesh.vertices_m) {
    vertices.insert(vertices.end(), {vertex.x(), vertex.y(), vertex.z()});
  }
  std::vector<dTriIndex> indices;
  indices.reserve(mesh.triangles.size() * 3);
  for (const auto& triangle : mesh.triangles) {
    indices.insert(indices.end(), {triangle[0], triangle[1], triangle[2]});
  }
  dTriMeshDataID data = dGeomTriMeshDataCreate();
  dGeomTriMeshDataBuildDouble(data, vertices.data(), 3 * sizeof(dReal),
                              static_cast<int>(mesh.vertices_m.size()), indices.data(),
                              static_cast<int>(indices.size()), 3 * sizeof(dTriIndex));
  dGeomID trimesh = dCreateTriMesh(nullptr, data, nullptr, nullptr, nullptr);

  const Aabb box = bounds(mesh);
  const Vector3 centre = 0.5 * (box.min + box.max);
  const Vector3 size = (box.max - box.min).cwiseMax(1e-3) * 1.1;
  const double radius = 0.5 * size.norm();
  const std::array<dGeomID, 3> enclosing = {dCreateBox(nullptr, size.x(), size.y(), size.z()),
                                            dCreateSphere(nullptr, radius),
                                            dCreateCapsule(nullptr, radius, 1e-3)};
  std::array<dContactGeom, 64> contacts{};
  const std::lock_guard<PriorityInheritanceMutex> lock(ode_global_mutex());
  for (const dGeomID geom : enclosing) {
    dGeomSetPosition(geom, centre.x(), centre.y(), centre.z());
    // As the legality check asks (one contact, unimportant) and as stage 2
    // asks (many), so both paths have met the whole mesh.
    dCollide(geom, trimesh, static_cast<int>(1u | CONTACTS_UNIMPORTANT), contacts.data(),
             sizeof(dContactGeom));
    dCollide(geom, trimesh, static_cast<int>(contacts.size()), contacts.data(),
             sizeof(dContactGeom));
    dGeomDestroy(geom);
  }
  dGeomDestroy(trimesh);
  dGeomTriMeshDataDestroy(data);
}

void warm_up_ode_trimesh_caches(const ObjectModel& object) {
  warm_up_ode_trimesh_caches(object.mesh);
  for (const Obstacle& obstacle : object.obstacles) {
    if (obstacle.shape == Obstacle::Shape::cylinder) {
      warm_up_ode_trimesh_caches(make_cylinder(obstacle.radius_m, obstacle.height_m));
    }
  }
}

}  // namespace planner::models
