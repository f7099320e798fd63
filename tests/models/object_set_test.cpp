// The built-in object set: every object loads, is solid, rests on its
// support and has sensible mass properties.
#include "planner/models/object_set.hpp"

#include <gtest/gtest.h>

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
