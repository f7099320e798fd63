// ODE per-thread initialisation.
#include "planner/models/ode_thread.hpp"

#include <ode/ode.h>

#include <stdexcept>

namespace planner::models {

PriorityInheritanceMutex& ode_global_mutex() noexcept {
  static PriorityInheritanceMutex mutex;
  return mutex;
}

OdeThreadScope::OdeThreadScope() {
  const std::lock_guard<PriorityInheritanceMutex> lock(ode_global_mutex());
  if (dInitODE2(0) == 0) {
    throw std::runtime_error("ODE: dInitODE2 failed");
  }
  if (dAllocateODEDataForThread(static_cast<unsigned>(dAllocateMaskAll)) == 0) {
    dCloseODE();
    throw std::runtime_error("ODE: dAllocateODEDataForThread failed");
  }
}

OdeThreadScope::~OdeThreadScope() {
  const std::lock_guard<PriorityInheritanceMutex> lock(ode_global_mutex());
  dCleanupODEAllDataForThread();
  dCloseODE();
}

}  // namespace planner::models
