// Qhull hulls of link meshes: exact on convex meshes, enclosing on concave
// ones, and the per-link volume excess of the third-party BH8-282 hand.
#include "planner/models/convex_hull.hpp"

#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>

#include "planner/models/hand_loader.hpp"
#include "planner/models/mass_properties.hpp"
#include "planner/models/primitives.hpp"

namespace planner::models {
namespace {

const std::string kSharedModels = std::string(HAND_SHARED_DIR) + "/models";
const std::string kUrdf = kSharedModels + "/barrett_hand_description/urdf/bh282.urdf";

TEST(ConvexHull, OfABoxIsTheBoxItself) {
  const TriangleMesh box = make_box(Vector3(0.04, 0.02, 0.01));
  const TriangleMesh hull = convex_hull(box, "box");
  EXPECT_EQ(hull.vertices_m.size(), 8u);
  EXPECT_EQ(hull.triangles.size(), 12u);
  const MeshTopology topology = check_topology(hull);
  EXPECT_TRUE(topology.watertight);
  EXPECT_TRUE(topology.consistently_oriented);
  // Outward: the signed volume is positive.
  EXPECT_NEAR(compute_mass_properties(hull).volume_m3, 0.04 * 0.02 * 0.01, 1e-12);
}

TEST(ConvexHull, OfATorusFillsItsHole) {
  const TriangleMesh torus = make_torus(0.03, 0.01);
  const TriangleMesh hull = convex_hull(torus, "torus");
  const double torus_volume = compute_mass_properties(torus).volume_m3;
  const double hull_volume = compute_mass_properties(hull).volume_m3;
  EXPECT_TRUE(check_topology(hull).watertight);
  // The hull holds every vertex (on or inside each face plane).
  for (const Vector3& v : torus.vertices_m) {
    for (const auto& t : hull.triangles) {
      const Vector3& a = hull.vertices_m[t[0]];
      const Vector3 n = (hull.vertices_m[t[1]] - a).cross(hull.vertices_m[t[2]] - a).normalized();
      ASSERT_LE(n.dot(v - a), 1e-9);
    }
  }
  // A flat disc of radius 40 mm, 20 mm thick (less the rounded rim).
  EXPECT_GT(hull_volume, 1.5 * torus_volume);
  EXPECT_LT(hull_volume, 3.1416 * 0.04 * 0.04 * 0.02);
}

TEST(ConvexHull, FlatVerticesAreRejectedNamingTheSource) {
  TriangleMesh flat;
  flat.vertices_m = {Vector3(0, 0, 0), Vector3(1, 0, 0), Vector3(0, 1, 0), Vector3(1, 1, 0)};
  flat.triangles = {{0, 1, 2}, {1, 3, 2}};
  try {
    (void)convex_hull(flat, "plate.stl");
    FAIL() << "a flat mesh has no hull";
  } catch (const std::runtime_error& error) {
    EXPECT_NE(std::string(error.what()).find("plate.stl"), std::string::npos) << error.what();
  }
}

TEST(ConvexHull, ThirdPartyBarrettLinksReportTheirVolumeExcess) {
  if (!std::filesystem::exists(kUrdf)) {
    GTEST_SKIP() << kUrdf << " is absent (the shared third-party models are not checked out)";
  }
  const HandModel hand = load_hand(kUrdf, PackagePath({kSharedModels}));
  const std::vector<LinkHullFit> fits = mesh_hull_fits(hand);
  ASSERT_EQ(fits.size(), 10u);  // palm and 9 finger links
  for (const LinkHullFit& fit : fits) {
    SCOPED_TRACE(fit.link);
    EXPECT_GT(fit.hull_vertices, 3u);
    EXPECT_GT(fit.mesh_volume_m3, 0.0);
    // A hull holds its mesh; these links are nearly convex.
    EXPECT_GE(fit.hull_volume_m3, fit.mesh_volume_m3 * (1.0 - 1e-9));
    EXPECT_LT(fit.volume_excess(), 1.0);
    RecordProperty(fit.link + "_volume_excess_percent",
                   std::to_string(100.0 * fit.volume_excess()));
  }
  std::printf("%s", format_hull_fits(fits).c_str());
}

}  // namespace
}  // namespace planner::models
