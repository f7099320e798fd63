// Pre-grows ODE's per-thread trimesh collider caches so that later
// collisions allocate nothing.
//
// Why: ODE 0.16's box/sphere/capsule-vs-trimesh colliders (OPCODE) collect
// the touched triangles into per-thread IceCore::Container buffers that grow
// (operator new) whenever a query touches more triangles than any before, so
// the first deep overlap after warm-up allocated (found with the allocation
// counter: Opcode::OBBCollider::_Collide -> Container::Resize). Colliding one
// geom of each kind that encloses the whole mesh once grows them to the
// mesh's triangle count, the most any later query against it can touch.
// CollisionWorld's constructor calls it for its object and obstacles, so
// every thread that builds a world (stage 1 and each stage-2 tester, inside
// their OdeThreadScope) is warmed up. Allocates (set-up time only).
#pragma once

#include "planner/models/object_model.hpp"
#include "planner/models/triangle_mesh.hpp"

namespace planner::models {

void warm_up_ode_trimesh_caches(const models::TriangleMesh& mesh);

// The object's mesh and its cylinder obstacles (ODE trimeshes too).
void warm_up_ode_trimesh_caches(const models::ObjectModel& object);

}  // namespace planner::models
