// Built-in objects. Dimensions are everyday sizes chosen by us (the paper
// shows the objects only in photographs); the object frame has its origin at
// the centre of the object's footprint with z up, so supports sit at z <= 0.
// Densities (kg/m^3, over the mesh's volume) make each weigh what the real
// object does: solid envelopes of containers as filled with water, walls as
// their material; the primitives keep the default (water). The masses these
// give are in object_set_test.
#include "planner/models/object_set.hpp"

#include <filesystem>
#include <functional>
#include <numbers>
#include <stdexcept>

#include "planner/models/primitives.hpp"

namespace planner::models {
namespace {

Obstacle table_below(double top_z_m) {
  Obstacle table;
  table.name = "table";
  table.shape = Obstacle::Shape::box;
  table.box_size_m = Vector3(1.2, 0.8, 0.04);
  table.X_ObjectObstacle = Pose(Eigen::Translation3d(0.0, 0.0, top_z_m - 0.02));
  return table;
}

ObjectModel on_table(std::string name, TriangleMesh mesh,
                     double density_kg_per_m3 = kDefaultObjectDensity_kg_per_m3) {
  ObjectModel object = make_object(std::move(name), std::move(mesh));
  object.density_kg_per_m3 = density_kg_per_m3;
  object.X_WorldObject = Pose(Eigen::Translation3d(0.0, 0.0, kTableTopHeight_m));
  object.obstacles.push_back(table_below(0.0));
  return object;
}

// Lifts a primitive centred on its frame so it rests on z = 0.
TriangleMesh resting(TriangleMesh mesh) {
  const double bottom = bounds(mesh).min.z();
  transform_mesh(mesh, Pose(Eigen::Translation3d(0.0, 0.0, -bottom)));
  return mesh;
}

ObjectModel on_stand(std::string name, TriangleMesh mesh, double stand_radius_m,
                     double stand_height_m, double density_kg_per_m3) {
  ObjectModel object = make_object(std::move(name), std::move(mesh));
  object.density_kg_per_m3 = density_kg_per_m3;
  object.X_WorldObject = Pose(Eigen::Translation3d(0.0, 0.0, kTableTopHeight_m + stand_height_m));
  Obstacle stand;
  stand.name = "stand";
  stand.shape = Obstacle::Shape::cylinder;
  stand.radius_m = stand_radius_m;
  stand.height_m = stand_height_m;
  stand.X_ObjectObstacle = Pose(Eigen::Translation3d(0.0, 0.0, -stand_height_m / 2.0));
  object.obstacles.push_back(stand);
  object.obstacles.push_back(table_below(-stand_height_m));
  return object;
}

TriangleMesh flask_mesh() {  // Erlenmeyer-like, solid
  return make_lathe({{0.0, 0.0},
                     {0.045, 0.0},
                     {0.047, 0.006},
                     {0.047, 0.015},
                     {0.016, 0.11},
                     {0.015, 0.165},
                     {0.018, 0.17},
                     {0.0, 0.17}});
}

TriangleMesh mug_mesh() {  // open cup with 4 mm walls and a torus handle
  TriangleMesh mug = make_lathe(
      {{0.0, 0.0}, {0.040, 0.0}, {0.040, 0.095}, {0.036, 0.095}, {0.036, 0.006}, {0.0, 0.006}});
  TriangleMesh handle = make_torus(0.022, 0.006);
  // Ring in the xz plane beside the wall; its inner side sits inside the wall.
  transform_mesh(handle, Pose(Eigen::Translation3d(0.066, 0.0, 0.048) *
                              Eigen::AngleAxisd(std::numbers::pi / 2.0, Vector3::UnitX())));
  append_mesh(mug, handle);
  return mug;
}

TriangleMesh bottle_mesh() {
  return make_lathe({{0.0, 0.0},
                     {0.033, 0.0},
                     {0.035, 0.004},
                     {0.035, 0.165},
                     {0.030, 0.185},
                     {0.014, 0.215},
                     {0.013, 0.245},
                     {0.015, 0.25},
                     {0.0, 0.25}});
}

TriangleMesh glass_mesh() {  // tumbler, 2.5 mm walls, 8 mm base
  return make_lathe(
      {{0.0, 0.0}, {0.030, 0.0}, {0.036, 0.12}, {0.0335, 0.12}, {0.028, 0.008}, {0.0, 0.008}});
}

TriangleMesh airplane_mesh() {  // fuselage, wings, tail plane and fin, nose along +x
  TriangleMesh plane = make_capsule(0.018, 0.22);
  transform_mesh(plane, Pose(Eigen::AngleAxisd(std::numbers::pi / 2.0, Vector3::UnitY())));
  TriangleMesh wings = make_box(Vector3(0.07, 0.34, 0.008));
  transform_mesh(wings, Pose(Eigen::Translation3d(0.02, 0.0, 0.0)));
  TriangleMesh tail = make_box(Vector3(0.04, 0.12, 0.006));
  transform_mesh(tail, Pose(Eigen::Translation3d(-0.115, 0.0, 0.0)));
  TriangleMesh fin = make_box(Vector3(0.04, 0.006, 0.06));
  transform_mesh(fin, Pose(Eigen::Translation3d(-0.115, 0.0, 0.03)));
  append_mesh(plane, wings);
  append_mesh(plane, tail);
  append_mesh(plane, fin);
  // Rests on its stand with the fuselage bottom at z = 0.
  transform_mesh(plane, Pose(Eigen::Translation3d(0.0, 0.0, 0.018)));
  return plane;
}

struct Builtin {
  const char* name;
  const char* description;
  std::function<ObjectModel()> make;
};

const std::vector<Builtin>& builtins() {
  static const std::vector<Builtin> table = {
      {"flask", "Erlenmeyer-like flask (17 cm) on a narrow 2 cm stand 15 cm high",
       // Solid envelope: a glass flask filled with water.
       [] { return on_stand("flask", flask_mesh(), 0.02, 0.15, 1000.0); }},
      {"mug", "mug, 8 cm wide, 9.5 cm high, with a handle, on a table",
       // Its 4 mm walls and handle in stoneware.
       [] { return on_table("mug", mug_mesh(), 2400.0); }},
      {"book", "closed book 16 x 23 x 3.5 cm lying on a table",
       // Paper and board.
       [] { return on_table("book", resting(make_box(Vector3(0.16, 0.23, 0.035))), 600.0); }},
      {"bottle", "bottle 7 cm wide, 25 cm high, on a table",
       // Solid envelope: full of water.
       [] { return on_table("bottle", bottle_mesh(), 1000.0); }},
      {"airplane", "model airplane (29 cm long, 34 cm span) on a 1.5 cm stand 12 cm high",
       // A hollow plastic desk model.
       [] { return on_stand("airplane", airplane_mesh(), 0.015, 0.12, 400.0); }},
      {"glass", "drinking glass 7 cm wide, 12 cm high, on a table",
       // Its 2.5 mm walls and 8 mm base in soda-lime glass.
       [] { return on_table("glass", glass_mesh(), 2500.0); }},
      {"box", "box 6 x 8 x 12 cm on a table",
       [] { return on_table("box", resting(make_box(Vector3(0.06, 0.08, 0.12)))); }},
      {"cylinder", "cylinder 7 cm wide, 15 cm high, on a table",
       [] { return on_table("cylinder", resting(make_cylinder(0.035, 0.15))); }},
      {"sphere", "sphere 8 cm wide on a table",
       [] { return on_table("sphere", resting(make_sphere(0.04))); }},
      {"capsule", "capsule 5 cm wide, 15 cm long, standing on a table",
       [] { return on_table("capsule", resting(make_capsule(0.025, 0.10))); }},
      {"cone", "cone 10 cm wide, 12 cm high, on a table",
       [] { return on_table("cone", resting(make_cone(0.05, 0.12))); }},
      {"torus", "torus 12 cm wide, 3 cm thick, lying on a table",
       [] { return on_table("torus", resting(make_torus(0.045, 0.015))); }},
  };
  return table;
}

}  // namespace

std::vector<BuiltinObjectInfo> builtin_objects() {
  std::vector<BuiltinObjectInfo> list;
  for (const auto& entry : builtins()) {
    list.push_back({entry.name, entry.description});
  }
  return list;
}

ObjectModel make_builtin_object(std::string_view name) {
  for (const auto& entry : builtins()) {
    if (name == entry.name) {
      return entry.make();
    }
  }
  std::string known;
  for (const auto& entry : builtins()) {
    known += known.empty() ? "" : ", ";
    known += entry.name;
  }
  throw std::invalid_argument("unknown object '" + std::string(name) + "' (built-ins: " + known +
                              "; or give a mesh file path)");
}

ObjectModel load_object_by_name_or_path(const std::string& name_or_path, double scale) {
  for (const auto& entry : builtins()) {
    if (name_or_path == entry.name) {
      return entry.make();
    }
  }
  if (name_or_path.find('/') == std::string::npos && name_or_path.find('.') == std::string::npos) {
    return make_builtin_object(name_or_path);  // throws with the list of names
  }
  return load_object(name_or_path, scale);
}

}  // namespace planner::models
