// OBJ export of the hand links and the object; see the header.
#include "sim/scene_export.hpp"

#include <cstdio>
#include <stdexcept>
#include <vector>

#include "planner/report/scene_geometry.hpp"

namespace sim {

namespace {

using planner::Pose;
using planner::models::TriangleMesh;
using planner::report::link_triangles;
using planner::report::obstacle_triangles;
using planner::report::transformed;

class ObjWriter {
 public:
  explicit ObjWriter(std::FILE* file) : file_(file) {}

  // One named object: the triangles of mesh (already in the object frame).
  void object(const std::string& name, const TriangleMesh& mesh) {
    std::fprintf(file_, "o %s\n", name.c_str());
    for (const planner::Vector3& v : mesh.vertices_m) {
      std::fprintf(file_, "v %.6f %.6f %.6f\n", v.x(), v.y(), v.z());
    }
    for (const auto& face : mesh.triangles) {
      std::fprintf(file_, "f %zu %zu %zu\n", base_ + face[0], base_ + face[1], base_ + face[2]);
    }
    base_ += mesh.vertices_m.size();
  }

 private:
  std::FILE* file_;
  std::size_t base_ = 1;  // OBJ indices are 1-based and global
};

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
  writer.object("object_" + object.name, object.mesh);
  for (const auto& obstacle : object.obstacles) {
    writer.object("obstacle_" + obstacle.name, obstacle_triangles(obstacle));
  }
  for (std::size_t i = 0; i < hand.link_count(); ++i) {
    const auto& link = hand.links()[i];
    const TriangleMesh mesh = link_triangles(link);
    if (!mesh.vertices_m.empty()) {
      writer.object("hand_" + link.name, transformed(mesh, X_ObjectLink[i]));
    }
  }
  if (std::fclose(file) != 0) {
    throw std::runtime_error(path + ": writing the scene file failed");
  }
}

}  // namespace sim
