// What the on-line planner has done, readable from any thread while it runs
// (relaxed atomics: each is a monotone count, no ordering implied).
#pragma once

#include <atomic>
#include <cstdint>

namespace planner::online {

struct PlannerCountersSnapshot {
  std::uint64_t slices = 0;
  std::uint64_t retargets = 0;
  std::uint64_t restarts = 0;  // stage 1 restarted: no solution for restart_without_solution_ns
  std::uint64_t stage1_steps = 0;
  std::uint64_t candidates_queued = 0;   // handed to the testers
  std::uint64_t candidates_dropped = 0;  // worst dropped because the queue was full
  // Candidates tested (their refinement closings are counted separately);
  // capped and the rejection reasons below describe the closing reported.
  std::uint64_t stage2_closings = 0;
  std::uint64_t stage2_capped = 0;    // of which hit the step cap or time budget
  std::uint64_t stage2_accepted = 0;  // of which were solutions
  // Why the others were rejected (each closing counts in at most one):
  std::uint64_t stage2_invalid_start = 0;     // pre-grasp in collision at the start
  std::uint64_t stage2_no_force_closure = 0;  // closed, but the contacts have no force closure
  std::uint64_t stage2_below_threshold = 0;   // force closure, epsilon under the threshold
  // Would have been accepted, but a link lies inside the object beyond the
  // validity bound (closing::PostureValidity).
  std::uint64_t stage2_invalid_posture = 0;
  // Would have been accepted, but dropped the object in the hold check's
  // lift test (HoldCheckConfig); hold_checks counts every lift test run.
  std::uint64_t stage2_not_held = 0;
  std::uint64_t stage2_hold_checks = 0;
  std::uint64_t results_dropped = 0;  // solutions lost because the result queue was full
  // Local refinement (GraspRefinementConfig): extra closings of perturbed
  // copies, and accepted grasps that came from one (also in stage2_accepted).
  std::uint64_t stage2_refinement_closings = 0;
  std::uint64_t stage2_refined_accepted = 0;
  // Planner-clock time the testers spent testing (all testers summed): over
  // testers x elapsed it says whether stage 2 or stage 1 limits the rate.
  std::uint64_t stage2_busy_ns = 0;
  // The testers' idle searches: steps run, and candidates of theirs tested
  // (also in stage2_closings).
  std::uint64_t idle_search_steps = 0;
  std::uint64_t idle_search_closings = 0;
  std::uint64_t snapshots_published = 0;
  // Planner clock when the first solution was published; -1 before.
  std::int64_t first_solution_ns = -1;
  std::int64_t started_ns = 0;  // planner clock at start() or the first slice
};

struct PlannerCounters {
  std::atomic<std::uint64_t> slices{0};
  std::atomic<std::uint64_t> retargets{0};
  std::atomic<std::uint64_t> restarts{0};
  std::atomic<std::uint64_t> stage1_steps{0};
  std::atomic<std::uint64_t> candidates_queued{0};
  std::atomic<std::uint64_t> candidates_dropped{0};
  std::atomic<std::uint64_t> stage2_closings{0};
  std::atomic<std::uint64_t> stage2_capped{0};
  std::atomic<std::uint64_t> stage2_accepted{0};
  std::atomic<std::uint64_t> stage2_invalid_start{0};
  std::atomic<std::uint64_t> stage2_no_force_closure{0};
  std::atomic<std::uint64_t> stage2_below_threshold{0};
  std::atomic<std::uint64_t> stage2_invalid_posture{0};
  std::atomic<std::uint64_t> stage2_not_held{0};
  std::atomic<std::uint64_t> stage2_hold_checks{0};
  std::atomic<std::uint64_t> results_dropped{0};
  std::atomic<std::uint64_t> stage2_refinement_closings{0};
  std::atomic<std::uint64_t> stage2_refined_accepted{0};
  std::atomic<std::uint64_t> stage2_busy_ns{0};
  std::atomic<std::uint64_t> idle_search_steps{0};
  std::atomic<std::uint64_t> idle_search_closings{0};
  std::atomic<std::uint64_t> snapshots_published{0};
  std::atomic<std::int64_t> first_solution_ns{-1};
  std::atomic<std::int64_t> started_ns{0};

  PlannerCountersSnapshot load() const noexcept {
    constexpr auto relaxed = std::memory_order_relaxed;
    PlannerCountersSnapshot copy;
    copy.slices = slices.load(relaxed);
    copy.retargets = retargets.load(relaxed);
    copy.restarts = restarts.load(relaxed);
    copy.stage1_steps = stage1_steps.load(relaxed);
    copy.candidates_queued = candidates_queued.load(relaxed);
    copy.candidates_dropped = candidates_dropped.load(relaxed);
    copy.stage2_closings = stage2_closings.load(relaxed);
    copy.stage2_capped = stage2_capped.load(relaxed);
    copy.stage2_accepted = stage2_accepted.load(relaxed);
    copy.stage2_invalid_start = stage2_invalid_start.load(relaxed);
    copy.stage2_no_force_closure = stage2_no_force_closure.load(relaxed);
    copy.stage2_below_threshold = stage2_below_threshold.load(relaxed);
    copy.stage2_invalid_posture = stage2_invalid_posture.load(relaxed);
    copy.stage2_not_held = stage2_not_held.load(relaxed);
    copy.stage2_hold_checks = stage2_hold_checks.load(relaxed);
    copy.results_dropped = results_dropped.load(relaxed);
    copy.stage2_refinement_closings = stage2_refinement_closings.load(relaxed);
    copy.stage2_refined_accepted = stage2_refined_accepted.load(relaxed);
    copy.stage2_busy_ns = stage2_busy_ns.load(relaxed);
    copy.idle_search_steps = idle_search_steps.load(relaxed);
    copy.idle_search_closings = idle_search_closings.load(relaxed);
    copy.snapshots_published = snapshots_published.load(relaxed);
    copy.first_solution_ns = first_solution_ns.load(relaxed);
    copy.started_ns = started_ns.load(relaxed);
    return copy;
  }
};

}  // namespace planner::online
