// An object to grasp: its mesh in the object frame, mass properties, max
// radius, a default pose in the world and the support obstacles it stands on.
// Immutable after construction; share it across threads by const reference.
#pragma once

#include <string>
#include <vector>

#include "planner/models/mass_properties.hpp"
#include "planner/models/triangle_mesh.hpp"

namespace planner::models {

// Density of an object nobody gave one (mesh files, primitives): water,
// i.e. a full drinks container or a solid plastic part (900-1200). The old
// lift test's fixed 100 g is a 35 mm x 150 mm cylinder at 173 kg/m^3.
inline constexpr double kDefaultObjectDensity_kg_per_m3 = 1000.0;

// A static obstacle near the object (table, stand), in the object frame.
struct Obstacle {
  enum class Shape { box, cylinder };
  std::string name;
  Shape shape = Shape::box;
  Vector3 box_size_m = Vector3::Zero();  // box only
  double radius_m = 0.0;                 // cylinder only, axis along z
  double height_m = 0.0;                 // cylinder only
  Pose X_ObjectObstacle = Pose::Identity();
};

struct ObjectModel {
  std::string name;
  TriangleMesh mesh;  // object frame, metres
  MassProperties mass;
  double max_radius_m = 0.0;  // from mass.center_of_mass_m
  // Uniform over the mesh's volume; the lift test's mass is
  // density_kg_per_m3 * mass.volume_m3 (mass_kg()).
  double density_kg_per_m3 = kDefaultObjectDensity_kg_per_m3;
  Pose X_WorldObject = Pose::Identity();
  std::vector<Obstacle> obstacles;
  // Load-time remarks (for example "not watertight: mass properties are a
  // best effort"); empty for a clean mesh.
  std::vector<std::string> warnings;

  double mass_kg() const noexcept { return density_kg_per_m3 * mass.volume_m3; }
};

// Validates the mesh (throws naming `name`), computes mass properties and
// max radius and records a warning when the mesh is not closed.
ObjectModel make_object(std::string name, TriangleMesh mesh);

// Reads a mesh file (OBJ, STL, OFF, PLY, DAE); see load_mesh.
ObjectModel load_object(const std::string& path, double scale = 1.0);

}  // namespace planner::models
