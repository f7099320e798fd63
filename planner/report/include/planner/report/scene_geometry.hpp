// The triangles of what a session shows: each hand link's collision shapes
// (boxes, spheres, capsules, cylinders tessellated; meshes as loaded) in the
// link's frame, and the object's support obstacles in the object frame. The
// OBJ scene export and the HTML report draw the same shapes.
#pragma once

#include "planner/models/hand_model.hpp"
#include "planner/models/object_model.hpp"
#include "planner/models/triangle_mesh.hpp"

namespace planner::report {

// All shapes of the link, in the link frame (metres); empty for a link
// without collision shapes.
planner::models::TriangleMesh link_triangles(const planner::models::Link& link);

// The obstacle (a box or an upright cylinder) in the object frame.
planner::models::TriangleMesh obstacle_triangles(const planner::models::Obstacle& obstacle);

// The mesh with every vertex moved by X.
planner::models::TriangleMesh transformed(const planner::models::TriangleMesh& mesh,
                                          const planner::Pose& X);

}  // namespace planner::report
