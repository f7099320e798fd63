// The two planning stages as the on-line planner sees them. The real ones
// (annealing in planner/search, closing checks in planner/closing) are
// adapted to these; tests use fakes.
#pragma once

#include <cstddef>

#include "planner/core/pose.hpp"
#include "planner/online/candidate.hpp"
#include "planner/online/candidate_outbox.hpp"
#include "planner/online/tested_grasp.hpp"

namespace planner::online {

// Stage 1: searches pre-grasps in a cone around the current hand pose.
// Called only from the planner's stage-1 thread.
class PreGraspSearch {
 public:
  virtual ~PreGraspSearch() = default;
  // Called on the thread that will run search(), before the first call
  // (per-thread set-up such as ODE data may allocate here). False: unusable.
  virtual bool begin_thread() noexcept { return true; }
  // Called on the same thread after the last call.
  virtual void end_thread() noexcept {}
  // The user's hand moved: the search now pivots around X_ObjectHand.
  virtual void retarget(const Pose& X_ObjectHand) noexcept = 0;
  // The user's posture wish changed (or ended: wish.any() false). Searches
  // that cannot use one ignore it.
  virtual void set_posture_wish(const PostureWish& wish) noexcept { (void)wish; }
  // Stage 2 found nothing for a while: start afresh around the same target
  // with a new random stream (an annealing walk can settle where the
  // potential quality is good and the closed grasps are not).
  virtual void restart() noexcept {}
  // Runs at most max_steps search steps and adds the candidates it finds to
  // `outbox` (which drops the worst when full). Returns the steps run.
  virtual std::size_t search(std::size_t max_steps, CandidateOutbox& outbox) noexcept = 0;
};

// Stage 2: one tester per thread, each with its own collision world.
class GraspTester {
 public:
  virtual ~GraspTester() = default;
  // As PreGraspSearch::begin_thread / end_thread, on the tester's thread.
  virtual bool begin_thread() noexcept { return true; }
  virtual void end_thread() noexcept {}
  // Closes the hand from `candidate` and fills `result` (the closed posture,
  // contacts, quality, closing status). Returns result.accepted. Bounded work.
  virtual bool test(const CandidatePreGrasp& candidate, TestedGrasp& result) noexcept = 0;
  // The hold check (OnlinePlannerConfig::hold_check): does this accepted
  // grasp hold the object? Sets grasp.hold_checked and grasp.held and
  // returns held. Bounded work (one lift test). A tester with no hold model
  // (the default, the tests' fakes) calls every grasp held.
  virtual bool check_hold(TestedGrasp& grasp) noexcept {
    grasp.hold_checked = true;
    grasp.held = true;
    return true;
  }
};

}  // namespace planner::online
