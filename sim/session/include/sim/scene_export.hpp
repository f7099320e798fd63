// Exports the final scene of a session, the hand's links at their joint
// angles and pose, the object and its support obstacles, as one Wavefront
// OBJ file (object frame, metres), one named object per link, for any 3D
// viewer (MeshLab, Blender, f3d).
#pragma once

#include <span>
#include <string>

#include "planner/core/pose.hpp"
#include "planner/models/hand_model.hpp"
#include "planner/models/object_model.hpp"

namespace sim {

// Throws std::runtime_error if the file cannot be written.
void export_scene_obj(const std::string& path, const planner::models::HandModel& hand,
                      const planner::models::ObjectModel& object, const planner::Pose& X_ObjectHand,
                      std::span<const double> dofs_rad, std::span<const double> breakaway_at_rad);

}  // namespace sim
