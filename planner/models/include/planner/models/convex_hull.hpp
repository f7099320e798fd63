// Convex hulls of mesh link shapes (Qhull), computed once at hand load so
// imported mesh hands collide through the libccd narrow phase
// (hull_colliders.hpp) instead of OPCODE's trimesh-trimesh collider, and
// how well each hull fits its mesh: the hull encloses the mesh, so its
// volume excess over the mesh bounds how far a contact found on the hull
// can lie off the real surface, per link (reported at load, checked by
// tests/models/convex_hull_test).
#pragma once

#include <string>
#include <vector>

#include "planner/models/hand_model.hpp"
#include "planner/models/triangle_mesh.hpp"

namespace planner::models {

// The convex hull of the mesh's vertices as a closed triangle mesh, outward
// oriented (counter-clockwise from outside), holding only hull vertices.
// Throws std::runtime_error naming `source` when the vertices span no volume.
TriangleMesh convex_hull(const TriangleMesh& mesh, const std::string& source);

// One link's mesh shapes against their hulls.
struct LinkHullFit {
  std::string link;
  std::size_t mesh_triangles = 0;
  std::size_t hull_vertices = 0;
  double mesh_volume_m3 = 0.0;
  double hull_volume_m3 = 0.0;
  // False when a mesh is not closed: its volume (signed tetrahedra over an
  // open surface) and so the excess are then estimates.
  bool mesh_closed = true;
  // (hull - mesh) / mesh volume.
  double volume_excess() const noexcept {
    return mesh_volume_m3 > 0.0 ? (hull_volume_m3 - mesh_volume_m3) / mesh_volume_m3 : 0.0;
  }
};

// Every link with mesh shapes, in link order (empty for primitive hands).
std::vector<LinkHullFit> mesh_hull_fits(const HandModel& hand);

// One line per link, "bh_base_link: 1204 triangles, hull 96 vertices,
// volume 41.2 -> 48.0 cm^3 (+16.5 %)", for load reports and logs.
std::string format_hull_fits(const std::vector<LinkHullFit>& fits);

}  // namespace planner::models
