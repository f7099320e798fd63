// Primitives, mesh files (OBJ, STL, OFF through Assimp) and mass properties.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>

#include "planner/models/mass_properties.hpp"
#include "planner/models/mesh_loader.hpp"
#include "planner/models/object_model.hpp"
#include "planner/models/primitives.hpp"
#include "test_support/scratch_folder.hpp"

namespace planner::models {
namespace {

namespace fs = std::filesystem;
constexpr double kPi = std::numbers::pi;

fs::path temp_file(const std::string& name) {
  static const test_support::ScratchFolder folder{"models_mesh_test"};
  return folder / name;
}

TEST(Primitives, AreClosedAndOutwardOriented) {
  const std::vector<TriangleMesh> meshes = {make_box(Vector3(0.1, 0.2, 0.3)),
                                            make_sphere(0.05),
                                            make_cylinder(0.03, 0.1),
                                            make_capsule(0.02, 0.1),
                                            make_cone(0.04, 0.12),
                                            make_torus(0.05, 0.01),
                                            make_bowl(0.07, 0.008)};
  for (const auto& mesh : meshes) {
    const MeshTopology topology = check_topology(mesh);
    EXPECT_TRUE(topology.watertight);
    EXPECT_TRUE(topology.consistently_oriented);
    EXPECT_GT(compute_mass_properties(mesh).volume_m3, 0.0);
  }
}

TEST(MassProperties, BoxMatchesClosedForm) {
  // Box a x b x c: V = abc, Ixx = V (b^2 + c^2) / 12 per unit density.
  TriangleMesh box = make_box(Vector3(0.1, 0.2, 0.3));
  transform_mesh(box, Pose(Eigen::Translation3d(1.0, 2.0, 3.0)));
  const MassProperties mass = compute_mass_properties(box);
  EXPECT_TRUE(mass.exact);
  EXPECT_NEAR(mass.volume_m3, 0.006, 1e-15);
  EXPECT_TRUE(mass.center_of_mass_m.isApprox(Vector3(1.0, 2.0, 3.0), 1e-12));
  EXPECT_NEAR(mass.inertia_per_density_m5(0, 0), 0.006 * (0.04 + 0.09) / 12.0, 1e-15);
  EXPECT_NEAR(mass.inertia_per_density_m5(1, 1), 0.006 * (0.01 + 0.09) / 12.0, 1e-15);
  EXPECT_NEAR(mass.inertia_per_density_m5(2, 2), 0.006 * (0.01 + 0.04) / 12.0, 1e-15);
  EXPECT_NEAR(mass.inertia_per_density_m5(0, 1), 0.0, 1e-15);
}

TEST(MassProperties, SphereApproachesClosedForm) {
  // 64 x 32 facets: the inscribed polyhedron is within 0.5 % of 4/3 pi r^3.
  const double r = 0.05;
  const MassProperties mass = compute_mass_properties(make_sphere(r, 64, 32));
  const double volume = 4.0 / 3.0 * kPi * r * r * r;
  EXPECT_NEAR(mass.volume_m3, volume, 0.005 * volume);
  EXPECT_NEAR(mass.inertia_per_density_m5(2, 2), 0.4 * volume * r * r, 0.01 * 0.4 * volume * r * r);
  EXPECT_LT(mass.center_of_mass_m.norm(), 1e-12);
}

TEST(MassProperties, TorusVolumeIsTwoPiSquaredRr2) {
  const double major = 0.05;
  const double minor = 0.01;
  const double volume = 2.0 * kPi * kPi * major * minor * minor;
  EXPECT_NEAR(compute_mass_properties(make_torus(major, minor, 96, 48)).volume_m3, volume,
              0.005 * volume);
}

TEST(MassProperties, BowlVolumeIsTheShellBetweenTwoHemispheres) {
  const double outer = 0.07;
  const double wall = 0.008;
  const double inner = outer - wall;
  const double volume = 2.0 / 3.0 * kPi * (outer * outer * outer - inner * inner * inner);
  const TriangleMesh bowl = make_bowl(outer, wall, 96, 32);
  EXPECT_NEAR(compute_mass_properties(bowl).volume_m3, volume, 0.005 * volume);
  const Aabb box = bounds(bowl);
  EXPECT_NEAR(box.min.z(), -outer, 1e-12);
  EXPECT_NEAR(box.max.z(), 0.0, 1e-12);
}

TEST(ObjectModel, MaxRadiusIsFarthestVertexFromCentreOfMass) {
  const ObjectModel box = make_object("box", make_box(Vector3(0.2, 0.2, 0.2)));
  EXPECT_NEAR(box.max_radius_m, std::sqrt(3.0) * 0.1, 1e-12);
  EXPECT_TRUE(box.warnings.empty());
}

TEST(MeshLoader, ReadsObjStlAndOffWithTheSameVolume) {
  // A unit-ish tetrahedron written in three formats: V = 1/6 * 0.1^3.
  const fs::path obj = temp_file("tetra.obj");
  std::ofstream(obj) << "v 0 0 0\nv 0.1 0 0\nv 0 0.1 0\nv 0 0 0.1\n"
                        "f 1 3 2\nf 1 2 4\nf 1 4 3\nf 2 3 4\n";
  const fs::path off = temp_file("tetra.off");
  std::ofstream(off) << "OFF\n4 4 0\n0 0 0\n0.1 0 0\n0 0.1 0\n0 0 0.1\n"
                        "3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n";
  const fs::path stl = temp_file("tetra.stl");
  {
    std::ofstream out(stl);
    const char* facets[4][3] = {{"0 0 0", "0 0.1 0", "0.1 0 0"},
                                {"0 0 0", "0.1 0 0", "0 0 0.1"},
                                {"0 0 0", "0 0 0.1", "0 0.1 0"},
                                {"0.1 0 0", "0 0.1 0", "0 0 0.1"}};
    out << "solid tetra\n";
    for (const auto& facet : facets) {
      out << "facet normal 0 0 0\nouter loop\n";
      for (const char* vertex : facet) {
        out << "vertex " << vertex << "\n";
      }
      out << "endloop\nendfacet\n";
    }
    out << "endsolid tetra\n";
  }
  for (const fs::path& path : {obj, off, stl}) {
    const ObjectModel object = load_object(path.string());
    EXPECT_TRUE(object.mass.exact) << path;
    // Assimp keeps coordinates in single precision: 1e-6 relative.
    EXPECT_NEAR(object.mass.volume_m3, 0.001 / 6.0, 1e-6 * 0.001 / 6.0) << path;
    EXPECT_TRUE(object.warnings.empty()) << path;
  }
  // Scale 10: volume grows 1000 times.
  EXPECT_NEAR(load_object(obj.string(), 10.0).mass.volume_m3, 1.0 / 6.0, 1e-6 / 6.0);
}

TEST(MeshLoader, OpenMeshLoadsWithAWarning) {
  const fs::path obj = temp_file("open.obj");
  std::ofstream(obj) << "v 0 0 0\nv 0.1 0 0\nv 0 0.1 0\nv 0 0 0.1\nf 1 3 2\nf 1 2 4\nf 1 4 3\n";
  const ObjectModel object = load_object(obj.string());
  EXPECT_FALSE(object.mass.exact);
  ASSERT_FALSE(object.warnings.empty());
  EXPECT_NE(object.warnings[0].find("best effort"), std::string::npos) << object.warnings[0];
}

}  // namespace
}  // namespace planner::models
