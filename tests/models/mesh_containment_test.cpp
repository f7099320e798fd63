// MeshContainment (ray parity, three axes' majority) against the winding
// number (solid angles, planner/models/mesh_distance) on every built-in
// object's mesh and on random points in and around it; and against closed
// forms for a sphere and a torus, including points on the grid of the mesh's
// own vertex coordinates, where axis rays graze edges.
#include "planner/models/mesh_containment.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "planner/models/mesh_distance.hpp"
#include "planner/models/object_set.hpp"
#include "planner/models/primitives.hpp"

namespace {

using planner::Vector3;
using planner::models::MeshContainment;

TEST(MeshContainment, AgreesWithTheWindingNumberOnEveryBuiltinObject) {
  std::mt19937_64 random(5);
  std::size_t inside = 0;
  for (const auto& info : planner::models::builtin_objects()) {
    const planner::models::ObjectModel object = planner::models::make_builtin_object(info.name);
    const MeshContainment containment(object.mesh);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    const Vector3 low = containment.low() - Vector3::Constant(0.01);
    const Vector3 size = containment.high() - containment.low() + Vector3::Constant(0.02);
    std::size_t disagreements = 0;
    for (int i = 0; i < 400; ++i) {
      const Vector3 p = low + size.cwiseProduct(Vector3(unit(random), unit(random), unit(random)));
      const bool by_winding = planner::models::winding_number(object.mesh, p) > 0.5;
      const bool by_parity = containment.contains(p);
      disagreements += by_winding != by_parity ? 1 : 0;
      inside += by_winding ? 1 : 0;
    }
    EXPECT_EQ(disagreements, 0u) << info.name;
  }
  EXPECT_GT(inside, 400u);  // the points do land inside the objects too
}

TEST(MeshContainment, MatchesClosedFormsAndSurvivesRaysThroughEdges) {
  const planner::models::TriangleMesh torus = planner::models::make_torus(0.045, 0.015, 48, 24);
  const MeshContainment containment(torus);
  std::size_t wrong = 0, checked = 0;
  // Points on a 1 mm lattice through the middle of the ring: many share a
  // coordinate with mesh vertices (x = 0, y = 0, z = 0 planes).
  for (int i = -70; i <= 70; i += 2) {
    for (int j = -70; j <= 70; j += 5) {
      for (int k = -20; k <= 20; k += 2) {
        const Vector3 p(1e-3 * i, 1e-3 * j, 1e-3 * k);
        const double tube = std::hypot(std::hypot(p.x(), p.y()) - 0.045, p.z());
        if (std::abs(tube - 0.015) < 1e-3) {
          continue;  // within the faceting of the analytic surface
        }
        ++checked;
        wrong += containment.contains(p) != (tube < 0.015) ? 1 : 0;
      }
    }
  }
  EXPECT_EQ(wrong, 0u) << "of " << checked;
  const MeshContainment sphere(planner::models::make_sphere(0.05));
  EXPECT_TRUE(sphere.contains(Vector3::Zero()));
  EXPECT_FALSE(sphere.contains(Vector3(0.06, 0.0, 0.0)));
  EXPECT_NEAR(sphere.distance_to_surface_m(Vector3::Zero()), 0.05, 1e-3);
}

}  // namespace
