// The on-line planner for one hand and one object, assembled: distance
// fields, link samples, the annealing search (stage 1), one closing tester
// per thread (stage 2) and the OnlinePlanner pipeline. The firmware, the
// simulator and grasp-tool construct this; they hand it threads (Executor),
// a clock, the hand-pose input box and the snapshot output box.
//
// Construction allocates everything (and builds the object's distance
// fields, about a second for a built-in object); after start() only the
// per-thread set-up in each worker allocates.
#pragma once

#include <memory>
#include <vector>

#include "planner/closing/clearance_field.hpp"
#include "planner/closing/grasp_check.hpp"
#include "planner/closing/link_surface_samples.hpp"
#include "planner/core/latest_value_box.hpp"
#include "planner/core/monotonic_clock.hpp"
#include "planner/models/hand_model.hpp"
#include "planner/models/object_model.hpp"
#include "planner/models/signed_distance_field.hpp"
#include "planner/online/annealing_search.hpp"
#include "planner/online/closing_grasp_tester.hpp"
#include "planner/online/online_planner.hpp"
#include "planner/search/hand_object_search.hpp"

namespace planner::online {

// Stage 1 as the on-line planner runs it: candidates stream to stage 2 when
// their energy is below kOnlineCandidateEnergy, not only below 0 (the
// reference's rule). Why: the potential quality misjudges the open hand a
// few cm from the object (a level approach of the cylinder scores +50..+100,
// the contact-distance fallback, yet 12 of 12 such legal pre-grasps closed
// to force closure with epsilon ~0.2), so stage 2, the exact test, decides.
// Energy units: mean virtual-contact distance in mm (+50 per unit of normal
// misalignment) where positive.
inline constexpr double kOnlineCandidateEnergy = 60.0;
search::HandObjectSearchConfig online_search_config();

struct OnlineGraspPlannerConfig {
  // Stage-2 threads. Default: every core but the one stage 1 runs on (at
  // least one); grasp-tool's --threads sets it.
  std::size_t tester_count = 1;
  std::uint64_t seed = 1;
  OnlinePlannerConfig pipeline;
  search::HandObjectSearchConfig search = online_search_config();
  AnnealingSearchOptions search_flow;
  closing::GraspCheckConfig check;
  GraspRefinementConfig refinement;
  HoldCheckConfig hold_check;  // off here; the firmware turns it on
  // Threaded mode: each tester searches on its own (an annealing search of
  // its own seed, same target and restarts as stage 1) while stage 1 has no
  // candidate for it (OnlinePlanner's idle searches).
  bool tester_idle_search = true;
};

// All spare cores as testers: hardware threads minus one, at least one.
std::size_t default_tester_count() noexcept;

class OnlineGraspPlanner {
 public:
  // hand and object must outlive the planner; so must clock and the boxes.
  OnlineGraspPlanner(const models::HandModel& hand, const models::ObjectModel& object,
                     const OnlineGraspPlannerConfig& config, const MonotonicClock& clock,
                     LatestValueBox<HandPoseInput>& hand_input,
                     LatestValueBox<SolutionSnapshot>& snapshot_output,
                     const Pose& initial_X_ObjectHand);
  ~OnlineGraspPlanner();

  bool start(Executor& executor) { return pipeline_->start(executor); }
  void stop() noexcept { pipeline_->stop(); }
  void run_deterministic_slice() noexcept { pipeline_->run_deterministic_slice(); }

  OnlinePlanner& pipeline() noexcept { return *pipeline_; }
  const OnlinePlanner& pipeline() const noexcept { return *pipeline_; }
  std::uint64_t stage1_evaluations() const noexcept { return search_->evaluations(); }
  const closing::ClearanceField& clearance() const noexcept { return *clearance_; }
  const closing::LinkSurfaceSamples& samples() const noexcept { return *samples_; }
  const models::SignedDistanceField& distance_field() const noexcept { return *distance_field_; }

 private:
  std::unique_ptr<models::SignedDistanceField> distance_field_;
  std::unique_ptr<closing::ClearanceField> clearance_;
  std::unique_ptr<closing::LinkSurfaceSamples> samples_;
  std::unique_ptr<AnnealingSearch> search_;
  std::vector<std::unique_ptr<AnnealingSearch>> idle_searches_;
  std::vector<PreGraspSearch*> idle_search_pointers_;
  std::vector<std::unique_ptr<ClosingGraspTester>> testers_;
  std::vector<GraspTester*> tester_pointers_;
  std::unique_ptr<OnlinePlanner> pipeline_;
};

}  // namespace planner::online
