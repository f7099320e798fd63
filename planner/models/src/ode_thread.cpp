// ODE per-thread initialisation.
#include "planner/models/ode_thread.hpp"

#include <ode/ode.h>

#include <stdexcept>

#include "planner/models/convex_penetration.hpp"

namespace planner::models {

namespace {
// Scopes nest on one thread (a tester thread runs its closing checks and an
// idle stage-1 search, each with its own scope): only the outermost one
// allocates and cleans up the thread's ODE data, so an inner scope ending
// cannot pull it from under the outer one's geoms.
thread_local int scopes_on_this_thread = 0;
// Outermost scopes alive in the process (under ode_global_mutex): while it
// is 0 no thread is inside ODE, so the collider table can be written.
int outermost_scopes_in_process = 0;
}  // namespace

int OdeThreadScope::depth_on_this_thread() noexcept {
  return scopes_on_this_thread;
}

PriorityInheritanceMutex& ode_global_mutex() noexcept {
  static PriorityInheritanceMutex mutex;
  return mutex;
}

OdeThreadScope::OdeThreadScope() {
  if (scopes_on_this_thread++ > 0) {
    return;
  }
  const std::lock_guard<PriorityInheritanceMutex> lock(ode_global_mutex());
  if (dInitODE2(0) == 0) {
    scopes_on_this_thread = 0;
    throw std::runtime_error("ODE: dInitODE2 failed");
  }
  if (dAllocateODEDataForThread(static_cast<unsigned>(dAllocateMaskAll)) == 0) {
    dCloseODE();
    scopes_on_this_thread = 0;
    throw std::runtime_error("ODE: dAllocateODEDataForThread failed");
  }
  if (outermost_scopes_in_process++ == 0) {
    // ODE fills its collider table when first initialised (and again after
    // a full close): the libccd pairs go in each time, before any collide.
    register_convex_colliders();
  }
}

OdeThreadScope::~OdeThreadScope() {
  if (--scopes_on_this_thread > 0) {
    return;
  }
  const std::lock_guard<PriorityInheritanceMutex> lock(ode_global_mutex());
  --outermost_scopes_in_process;
  dCleanupODEAllDataForThread();
  dCloseODE();
}

}  // namespace planner::models
