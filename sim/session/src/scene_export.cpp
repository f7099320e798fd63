// OBJ export of the hand links and the object; see the header.
#include "sim/scene_export.hpp"

#include <cmath>
#include <cstdio>
#include <numbers>
#include <stdexcept>
#include <vector>

namespace sim {

namespace {

using planner::Pose;
using planner::Vector3;

class ObjWriter {
 public:
  explicit ObjWriter(std::FILE* file) : file_(file) {}

  void begin(const std::string& name) { std::fprintf(file_, "o %s\n", name.c_str()); }

  // Writes the triangles of vertices (already in the object frame).
  void triangles(const std::vector<Vector3>& vertices,
                 const std::vector<std::array<std::uint32_t, 3>>& faces) {
    for (const Vector3& v : vertices) {
      std::fprintf(file_, "v %.6f %.6f %.6f\n", v.x(), v.y(), v.z());
    }
    for (const auto& face : faces) {
      std::fprintf(file_, "f %zu %zu %zu\n", base_ + face[0], base_ + face[1], base_ + face[2]);
    }
    base_ += vertices.size();
  }

 private:
  std::FILE* file_;
  std::size_t base_ = 1;  // OBJ indices are 1-based and global
};

using Faces = std::vector<std::array<std::uint32_t, 3>>;

void box(const Vector3& size, const Pose& X, std::vector<Vector3>& v, Faces& f) {
  const Vector3 h = 0.5 * size;
  for (int i = 0; i < 8; ++i) {
    v.push_back(
        X * Vector3((i & 1) ? h.x() : -h.x(), (i & 2) ? h.y() : -h.y(), (i & 4) ? h.z() : -h.z()));
  }
  const std::uint32_t quads[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4},
                                     {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  for (const auto& q : quads) {
    f.push_back({q[0], q[1], q[2]});
    f.push_back({q[0], q[2], q[3]});
  }
}

// A capsule (caps of radius r at z = +-length/2), a cylinder (flat caps) or a
// sphere (length 0, caps only), tessellated in rings.
void round_shape(double radius, double length, bool flat_caps, const Pose& X,
                 std::vector<Vector3>& v, Faces& f) {
  constexpr int kSides = 16;
  constexpr int kCapRings = 4;
  std::vector<std::pair<double, double>> rings;  // (z, ring radius)
  if (flat_caps) {
    rings = {
        {-0.5 * length, 0.0}, {-0.5 * length, radius}, {0.5 * length, radius}, {0.5 * length, 0.0}};
  } else {
    for (int i = 0; i <= kCapRings; ++i) {
      const double a = -0.5 * std::numbers::pi + 0.5 * std::numbers::pi * i / kCapRings;
      rings.emplace_back(-0.5 * length + radius * std::sin(a), radius * std::cos(a));
    }
    for (int i = 0; i <= kCapRings; ++i) {
      const double a = 0.5 * std::numbers::pi * i / kCapRings;
      rings.emplace_back(0.5 * length + radius * std::sin(a), radius * std::cos(a));
    }
  }
  const auto first = static_cast<std::uint32_t>(v.size());
  for (const auto& [z, r] : rings) {
    for (int s = 0; s < kSides; ++s) {
      const double a = 2.0 * std::numbers::pi * s / kSides;
      v.push_back(X * Vector3(r * std::cos(a), r * std::sin(a), z));
    }
  }
  for (std::uint32_t ring = 0; ring + 1 < rings.size(); ++ring) {
    for (std::uint32_t s = 0; s < kSides; ++s) {
      const std::uint32_t a = first + ring * kSides + s;
      const std::uint32_t b = first + ring * kSides + (s + 1) % kSides;
      f.push_back({a, b, b + kSides});
      f.push_back({a, b + kSides, a + kSides});
    }
  }
}

void shape(const planner::models::CollisionShape& s, const Pose& X_ObjectShape,
           std::vector<Vector3>& v, Faces& f) {
  using Type = planner::models::CollisionShape::Type;
  switch (s.type) {
    case Type::box:
      box(s.box_size_m, X_ObjectShape, v, f);
      break;
    case Type::sphere:
      round_shape(s.radius_m, 0.0, false, X_ObjectShape, v, f);
      break;
    case Type::capsule:
      round_shape(s.radius_m, s.length_m, false, X_ObjectShape, v, f);
      break;
    case Type::cylinder:
      round_shape(s.radius_m, s.length_m, true, X_ObjectShape, v, f);
      break;
    case Type::mesh:
      if (s.mesh) {
        const auto first = static_cast<std::uint32_t>(v.size());
        for (const Vector3& p : s.mesh->vertices_m) {
          v.push_back(X_ObjectShape * p);
        }
        for (const auto& t : s.mesh->triangles) {
          f.push_back({first + t[0], first + t[1], first + t[2]});
        }
      }
      break;
  }
}

}  // namespace

void export_scene_obj(const std::string& path, const planner::models::HandModel& hand,
                      const planner::models::ObjectModel& object, const Pose& X_ObjectHand,
                      std::span<const double> dofs_rad, std::span<const double> breakaway_at_rad) {
  std::vector<double> joints(hand.joint_count(), 0.0);
  std::vector<Pose> X_ObjectLink(hand.link_count(), Pose::Identity());
  if (!hand.dofs_to_joints(dofs_rad, breakaway_at_rad, joints) ||
      !hand.forward_kinematics_joints(joints, X_ObjectHand, X_ObjectLink)) {
    throw std::runtime_error(path + ": the hand posture does not fit the hand model");
  }
  std::FILE* file = std::fopen(path.c_str(), "w");
  if (file == nullptr) {
    throw std::runtime_error(path + ": cannot write the scene file");
  }
  std::fprintf(file, "# handsim final scene: hand '%s', object '%s' (object frame, metres)\n",
               hand.name().c_str(), object.name.c_str());
  ObjWriter writer(file);
  writer.begin("object_" + object.name);
  writer.triangles(object.mesh.vertices_m, object.mesh.triangles);
  for (const auto& obstacle : object.obstacles) {
    std::vector<Vector3> v;
    Faces f;
    if (obstacle.shape == planner::models::Obstacle::Shape::box) {
      box(obstacle.box_size_m, obstacle.X_ObjectObstacle, v, f);
    } else {
      round_shape(obstacle.radius_m, obstacle.height_m, true, obstacle.X_ObjectObstacle, v, f);
    }
    writer.begin("obstacle_" + obstacle.name);
    writer.triangles(v, f);
  }
  for (std::size_t i = 0; i < hand.link_count(); ++i) {
    const auto& link = hand.links()[i];
    std::vector<Vector3> v;
    Faces f;
    for (const auto& s : link.shapes) {
      shape(s, X_ObjectLink[i] * s.X_LinkShape, v, f);
    }
    if (!v.empty()) {
      writer.begin("hand_" + link.name);
      writer.triangles(v, f);
    }
  }
  if (std::fclose(file) != 0) {
    throw std::runtime_error(path + ": writing the scene file failed");
  }
}

}  // namespace sim
