// ODE set-up for one thread: dInitODE2 (reference-counted by ODE) and
// dAllocateODEDataForThread for the calling thread. Make one on every thread
// that uses a CollisionWorld, before creating it, and keep it alive while
// that thread collides.
#pragma once

#include <mutex>

#include "planner/core/priority_inheritance_mutex.hpp"

namespace planner::models {

// One process-wide lock for ODE's shared state. Why: Debian's ODE 0.16 is
// built without ODE_EXT_mt_collisions (dGetConfiguration() lacks it), so
// OPCODE's trimesh collider caches are a single global instance and
// dAllocateODEDataForThread gives no thread its own. Trimesh collisions on
// two planner threads at once (stage 1 and a tester) corrupted them: the
// threaded planner segfaulted in OBBCollider within a few runs. Every
// dCollide in the planner, and ODE's reference-counted init/close, hold it.
// Uncontended it costs tens of ns against the ~5-20 us of a dCollide.
// Priority inheritance: handsim --realtime steps its device physics (ODE) on
// a SCHED_FIFO thread that must not wait behind a preempted planner thread.
PriorityInheritanceMutex& ode_global_mutex() noexcept;

class OdeThreadScope {
 public:
  OdeThreadScope();
  ~OdeThreadScope();
  OdeThreadScope(const OdeThreadScope&) = delete;
  OdeThreadScope& operator=(const OdeThreadScope&) = delete;

  // Scopes alive on the calling thread (they nest: only the outermost sets
  // up and cleans up). A scope must end on the thread that made it.
  static int depth_on_this_thread() noexcept;
};

}  // namespace planner::models
