// ODE set-up for one thread: dInitODE2 (reference-counted by ODE) and
// dAllocateODEDataForThread for the calling thread. Make one on every thread
// that uses a CollisionWorld, before creating it, and keep it alive while
// that thread collides.
#pragma once

namespace planner::models {

class OdeThreadScope {
 public:
  OdeThreadScope();
  ~OdeThreadScope();
  OdeThreadScope(const OdeThreadScope&) = delete;
  OdeThreadScope& operator=(const OdeThreadScope&) = delete;
};

}  // namespace planner::models
