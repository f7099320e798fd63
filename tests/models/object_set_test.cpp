// The built-in object set: every object loads, is solid, rests on its
// support and has sensible mass properties.
#include "planner/models/object_set.hpp"

#include <gtest/gtest.h>

#include "planner/models/primitives.hpp"

namespace planner::models {
namespace {

TEST(ObjectSet, ListsThePapersObjects) {
  std::vector<std::string> names;
  for (const auto& info : builtin_objects()) {
    names.push_back(info.name);
    EXPECT_FALSE(info.description.empty());
  }
  for (const char* expected : {"flask", "mug", "book", "bottle", "airplane", "glass", "box",
                               "cylinder", "sphere", "capsule", "cone", "torus"}) {
    EXPECT_NE(std::find(names.begin(), names.end(), expected), names.end()) << expected;
  }
}

TEST(ObjectSet, EveryObjectHasVolumeASupportAndRestsOnIt) {
  for (const auto& info : builtin_objects()) {
    const ObjectModel object = make_builtin_object(info.name);
    EXPECT_GT(object.mass.volume_m3, 0.0) << info.name;
    EXPECT_GT(object.max_radius_m, 0.0) << info.name;
    ASSERT_FALSE(object.obstacles.empty()) << info.name;
    // Object bottom at z = 0 of its frame, the first support's top there too.
    EXPECT_NEAR(bounds(object.mesh).min.z(), 0.0, 1e-9) << info.name;
    const Obstacle& support = object.obstacles.front();
    const double top =
        support.X_ObjectObstacle.translation().z() +
        (support.shape == Obstacle::Shape::box ? support.box_size_m.z() : support.height_m) / 2.0;
    EXPECT_NEAR(top, 0.0, 1e-9) << info.name;
    EXPECT_GE(object.X_WorldObject.translation().z(), kTableTopHeight_m) << info.name;
  }
}

// Mass = density x mesh volume, each built-in weighing about what the real
// object does (object_set.cpp's densities); primitives at the default.
TEST(ObjectSet, BuiltinMassesAreEverydayMasses) {
  struct Expected {
    const char* name;
    double min_kg;
    double max_kg;
  };
  for (const Expected& expected : {Expected{"flask", 0.3, 0.6}, Expected{"mug", 0.25, 0.4},
                                   Expected{"book", 0.5, 1.0}, Expected{"bottle", 0.5, 1.0},
                                   Expected{"airplane", 0.1, 0.3}, Expected{"glass", 0.15, 0.3}}) {
    const ObjectModel object = make_builtin_object(expected.name);
    EXPECT_GE(object.mass_kg(), expected.min_kg) << expected.name;
    EXPECT_LE(object.mass_kg(), expected.max_kg) << expected.name;
    EXPECT_DOUBLE_EQ(object.mass_kg(), object.density_kg_per_m3 * object.mass.volume_m3);
  }
  const ObjectModel cylinder = make_builtin_object("cylinder");
  EXPECT_DOUBLE_EQ(cylinder.density_kg_per_m3, kDefaultObjectDensity_kg_per_m3);
  // 35 mm x 150 mm of water, 577 g (the faceted mesh a little less).
  EXPECT_NEAR(cylinder.mass_kg(), 0.577, 0.01);
}

TEST(ObjectSet, MeshObjectsGetTheDefaultDensity) {
  const ObjectModel object = make_object("cube", make_box(Vector3(0.1, 0.1, 0.1)));
  EXPECT_DOUBLE_EQ(object.density_kg_per_m3, kDefaultObjectDensity_kg_per_m3);
  EXPECT_NEAR(object.mass_kg(), 1.0, 1e-9);  // a litre of water
}

TEST(ObjectSet, SingleShellObjectsAreWatertight) {
  for (const char* name : {"flask", "book", "bottle", "glass", "cylinder", "sphere", "torus"}) {
    const ObjectModel object = make_builtin_object(name);
    EXPECT_TRUE(object.mass.exact) << name;
    EXPECT_TRUE(object.warnings.empty()) << name;
  }
}

TEST(ObjectSet, FlaskStandsOnANarrowStandAboveTheTable) {
  const ObjectModel flask = make_builtin_object("flask");
  ASSERT_EQ(flask.obstacles.size(), 2u);
  EXPECT_EQ(flask.obstacles[0].name, "stand");
  EXPECT_LT(flask.obstacles[0].radius_m, 0.03);
  EXPECT_EQ(flask.obstacles[1].name, "table");
}

TEST(ObjectSet, UnknownNameListsTheBuiltins) {
  try {
    make_builtin_object("teapot");
    FAIL() << "expected an error";
  } catch (const std::invalid_argument& error) {
    EXPECT_NE(std::string(error.what()).find("mug"), std::string::npos) << error.what();
  }
}

}  // namespace
}  // namespace planner::models
