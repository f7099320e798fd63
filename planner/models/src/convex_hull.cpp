// Qhull convex hulls of link meshes and their fit (see convex_hull.hpp).
#include "planner/models/convex_hull.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <memory>
#include <sstream>
#include <stdexcept>
#include <vector>

#include "planner/models/mass_properties.hpp"

extern "C" {
#include <libqhull_r/qhull_ra.h>
}

namespace planner::models {

namespace {

// Qhull's error stream, closed with the hull.
struct FileCloser {
  void operator()(std::FILE* file) const noexcept {
    if (file != nullptr) {
      std::fclose(file);
    }
  }
};

}  // namespace

TriangleMesh convex_hull(const TriangleMesh& mesh, const std::string& source) {
  std::vector<coordT> points;
  points.reserve(3 * mesh.vertices_m.size());
  for (const Vector3& v : mesh.vertices_m) {
    points.insert(points.end(), {v.x(), v.y(), v.z()});
  }
  if (mesh.vertices_m.size() < 4) {
    throw std::runtime_error(source + ": fewer than 4 vertices, no convex hull");
  }
  const std::unique_ptr<std::FILE, FileCloser> quiet(std::fopen("/dev/null", "w"));
  // Qt: triangulated output (ODE's dConvex and our support function take
  // any polygons, but triangles keep the orientation check below simple).
  char options[] = "qhull Qt";
  qhT qh_storage;
  qhT* qh = &qh_storage;
  qh_zero(qh, quiet.get());
  const int exit_code = qh_new_qhull(qh, 3, static_cast<int>(mesh.vertices_m.size()), points.data(),
                                     False, options, nullptr, quiet.get());
  TriangleMesh hull;
  if (exit_code == 0) {
    // Qhull's point ids -> the hull's own vertex indices.
    std::vector<int> index_of(mesh.vertices_m.size(), -1);
    vertexT* vertex = nullptr;
    FORALLvertices {
      const int id = qh_pointid(qh, vertex->point);
      index_of[static_cast<std::size_t>(id)] = static_cast<int>(hull.vertices_m.size());
      hull.vertices_m.push_back(mesh.vertices_m[static_cast<std::size_t>(id)]);
    }
    facetT* facet = nullptr;
    FORALLfacets {
      std::array<std::uint32_t, 3> triangle{};
      std::size_t corner = 0;
      vertexT** vertexp = nullptr;
      FOREACHvertex_(facet->vertices) {
        if (corner < 3) {
          triangle[corner] = static_cast<std::uint32_t>(
              index_of[static_cast<std::size_t>(qh_pointid(qh, vertex->point))]);
        }
        ++corner;
      }
      if (corner != 3) {
        continue;  // not with Qt
      }
      // Qhull's vertex order carries no orientation: take it from the
      // facet's outward normal.
      const Vector3 outward(facet->normal[0], facet->normal[1], facet->normal[2]);
      const Vector3& a = hull.vertices_m[triangle[0]];
      if ((hull.vertices_m[triangle[1]] - a).cross(hull.vertices_m[triangle[2]] - a).dot(outward) <
          0.0) {
        std::swap(triangle[1], triangle[2]);
      }
      hull.triangles.push_back(triangle);
    }
  }
  qh_freeqhull(qh, !qh_ALL);
  int still_long = 0;
  int total_long = 0;
  qh_memfreeshort(qh, &still_long, &total_long);
  if (exit_code != 0 || hull.triangles.size() < 4) {
    throw std::runtime_error(source + ": the mesh's vertices span no volume (Qhull exit code " +
                             std::to_string(exit_code) + "), no convex hull");
  }
  return hull;
}

std::vector<LinkHullFit> mesh_hull_fits(const HandModel& hand) {
  std::vector<LinkHullFit> fits;
  for (const Link& link : hand.links()) {
    LinkHullFit fit;
    fit.link = link.name;
    bool any = false;
    for (const CollisionShape& shape : link.shapes) {
      if (shape.type != CollisionShape::Type::mesh || !shape.mesh || !shape.hull) {
        continue;
      }
      any = true;
      const MassProperties mesh = compute_mass_properties(*shape.mesh);
      fit.mesh_triangles += shape.mesh->triangles.size();
      fit.hull_vertices += shape.hull->vertices_m.size();
      fit.mesh_volume_m3 += std::abs(mesh.volume_m3);
      fit.hull_volume_m3 += compute_mass_properties(*shape.hull).volume_m3;
      fit.mesh_closed = fit.mesh_closed && mesh.exact;
    }
    if (any) {
      fits.push_back(fit);
    }
  }
  return fits;
}

std::string format_hull_fits(const std::vector<LinkHullFit>& fits) {
  std::ostringstream out;
  out.setf(std::ios::fixed);
  for (const LinkHullFit& fit : fits) {
    out.precision(2);
    out << fit.link << ": " << fit.mesh_triangles << " triangles, hull " << fit.hull_vertices
        << " vertices, volume " << fit.mesh_volume_m3 * 1e6 << " -> " << fit.hull_volume_m3 * 1e6
        << " cm^3 (+";
    out.precision(1);
    out << 100.0 * fit.volume_excess() << " %" << (fit.mesh_closed ? "" : ", mesh not closed")
        << ")\n";
  }
  return out.str();
}

}  // namespace planner::models
