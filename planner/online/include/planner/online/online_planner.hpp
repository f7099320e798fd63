// The on-line planner (paper §2.2-3): stage 1 (annealing) and N stage-2
// testers run concurrently; candidates flow through bounded lock-free queues
// (one single-producer/single-consumer lane per tester, each way);
// at the start of every planning slice the user's hand pose is read and the
// search re-targeted; up to K solutions are re-ranked and published as an
// immutable SolutionSnapshot through a latest-value box the RT loop reads
// without locks. With the hold check on, a solution is published only once
// a tester's check_hold() passed it: stage 1 sends the best-ranked unchecked
// solution to a tester (one at a time per tester, ahead of its candidates),
// the verdict comes back on its own lane, and a grasp that drops leaves the
// list.
//
// Threads come from the caller (Executor); time from the caller
// (MonotonicClock). run_deterministic_slice() runs everything on the calling
// thread with step counts instead of deadlines, for reproducible tests.
#pragma once

#include <atomic>
#include <boost/lockfree/spsc_queue.hpp>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <span>
#include <vector>

#include "planner/core/latest_value_box.hpp"
#include "planner/core/monotonic_clock.hpp"
#include "planner/core/pose.hpp"
#include "planner/online/candidate.hpp"
#include "planner/online/candidate_outbox.hpp"
#include "planner/online/executor.hpp"
#include "planner/online/planner_counters.hpp"
#include "planner/online/solution_list.hpp"
#include "planner/online/solution_snapshot.hpp"
#include "planner/online/stage_interfaces.hpp"
#include "planner/online/tested_grasp.hpp"

namespace planner::online {

struct OnlinePlannerConfig {
  // Hand pose read and solutions re-ranked at most this far apart.
  std::int64_t slice_period_ns = 200'000'000;
  // Stage 1 checks the clock, flushes candidates and collects results after
  // every batch of this many steps.
  std::size_t stage1_steps_per_batch = 25;
  // Threaded mode: stage 1 restarts (PreGraspSearch::restart) when the
  // current target has had no solution for this long since the last restart
  // or move beyond 5 mm / 9 deg (target_motion.hpp; tracker noise does not
  // count); 0 = never. Why: the time to a first solution has a long tail of walks stuck
  // in a region whose closings all fail (a level glass approach: 2 of 6
  // seeds found nothing in 2 s, their closings 80 % without force closure).
  std::int64_t restart_without_solution_ns = 250'000'000;
  std::size_t max_solutions = kMaxSolutions;  // K
  // Stage 1's sorted candidate buffer (GraspIt! keeps 20).
  std::size_t outbox_capacity = 20;
  // Each tester's lock-free candidate lane. Kept short on purpose: the
  // backlog waits in the sorted outbox, so a tester always gets the best
  // candidate there is when it becomes free.
  std::size_t candidate_queue_capacity = 2;
  // Each tester's lane of finished solutions back to stage 1.
  std::size_t result_queue_capacity = 8;
  SolutionRanking ranking{};
  // Threaded mode, with idle searches given: a tester whose lane is empty
  // runs this many steps of its own search before it looks again.
  std::size_t idle_search_steps_per_batch = 25;
  // Each idle search's own sorted candidate buffer.
  std::size_t idle_outbox_capacity = 8;
  // Publish only solutions whose hold check passed (GraspTester::check_hold;
  // closing_grasp_tester.hpp). Off: every accepted solution is shown.
  bool hold_check = false;
  // Deterministic mode: work per run_deterministic_slice().
  std::size_t deterministic_stage1_steps = 200;
  std::size_t deterministic_tests = 4;
  std::size_t deterministic_hold_checks = 1;  // with hold_check
};

class OnlinePlanner {
 public:
  // `testers` are used one per thread (threaded) or the first only
  // (deterministic). Every reference must outlive the planner.
  // initial_X_ObjectHand is used until the first value in hand_input.
  // `idle_searches`: empty, or one search per tester (each with its own
  // random stream), which that tester runs on its own thread whenever its
  // lane is empty, testing what it finds. Why: on a 2-core machine the one
  // tester waited for stage 1's candidates 50-75 % of the time on the slow
  // bench approaches; the idle search turns that wait into candidates.
  // It follows the same target and restarts as stage 1. Deterministic
  // slices do not use it. Allocates all its memory here.
  OnlinePlanner(const OnlinePlannerConfig& config, PreGraspSearch& search,
                std::span<GraspTester* const> testers, const MonotonicClock& clock,
                LatestValueBox<HandPoseInput>& hand_input,
                LatestValueBox<SolutionSnapshot>& snapshot_output, const Pose& initial_X_ObjectHand,
                std::span<PreGraspSearch* const> idle_searches = {});
  ~OnlinePlanner();
  OnlinePlanner(const OnlinePlanner&) = delete;
  OnlinePlanner& operator=(const OnlinePlanner&) = delete;

  // Threaded mode: starts the stage-1 worker and one worker per tester on
  // `executor`. Returns false (and starts nothing more) if a thread could not
  // be started; call stop() then.
  bool start(Executor& executor);
  // Asks every worker to stop, wakes idle testers and joins the executor.
  // Returns within about one stage-1 batch plus one closing check (or one
  // hold check, with it on). Idempotent.
  void stop() noexcept;
  bool running() const noexcept { return executor_ != nullptr; }

  // Deterministic mode (never together with start()): one slice on the
  // calling thread: read the hand pose, run deterministic_stage1_steps search
  // steps, test up to deterministic_tests candidates with the first tester,
  // re-rank and publish. The first call runs the stages' begin_thread();
  // destroy the planner on the same thread (it runs their end_thread()).
  void run_deterministic_slice() noexcept;

  PlannerCountersSnapshot counters() const noexcept { return counters_.load(); }

  // The ranked solutions with contacts and closing details. Only while not
  // running (after stop() or between deterministic slices).
  std::size_t solution_count() const noexcept { return solutions_.size(); }
  // Whether a grasp found for the current approach (target_motion.hpp) was
  // accepted: what stops stage-1 restarts. Same access rule as above.
  bool has_solution_for_current_target() const noexcept { return solution_since_search_start_; }
  const TestedGrasp& solution(std::size_t rank) const noexcept { return solutions_[rank]; }
  // The grasp the user was first shown: the best-ranked shown solution of
  // the first snapshot that held one (what a bench of the user's outcome must
  // judge, not whatever ranks first at the end). Same access rule as above;
  // meaningful once counters().first_solution_ns >= 0.
  const TestedGrasp& first_shown() const noexcept { return first_shown_; }

 private:
  class Stage1Worker;
  class TesterWorker;
  // Why SPSC lanes rather than one multi-consumer queue: Boost's MPMC queue
  // reads recycled nodes by design, which ThreadSanitizer (rightly, by the
  // C++ memory model) reports as a race; per-tester lanes are race-free.
  // What an idle search follows: stage 1's target and its restarts.
  struct SearchTarget {
    RowMajorPose X_ObjectHand{};
    std::uint64_t generation = 0;
    std::uint64_t restarts = 0;
    PostureWish posture_wish{};
  };
  struct TesterLane {
    TesterLane(std::size_t candidate_capacity, std::size_t result_capacity,
               std::size_t idle_capacity)
        : candidates(candidate_capacity),
          results(result_capacity),
          hold_requests(1),
          hold_verdicts(1),
          idle_outbox(idle_capacity) {}
    boost::lockfree::spsc_queue<CandidatePreGrasp> candidates;  // stage 1 -> tester
    boost::lockfree::spsc_queue<TestedGrasp> results;           // tester -> stage 1
    // Hold checks: at most one outstanding per lane (hold_outstanding, stage
    // 1's), so neither queue can be full when pushed to.
    boost::lockfree::spsc_queue<TestedGrasp> hold_requests;  // stage 1 -> tester
    boost::lockfree::spsc_queue<TestedGrasp> hold_verdicts;  // tester -> stage 1
    bool hold_outstanding = false;
    std::atomic<std::uint64_t> wakeups{0};  // bumped on push and on stop
    // Idle search (tester thread only, but for `target`, written by stage 1).
    PreGraspSearch* idle_search = nullptr;
    LatestValueBox<SearchTarget> target;
    CandidateOutbox idle_outbox;
    SearchTarget followed{};
    bool following = false;  // followed holds a target already acted on
  };

  void begin_slice(std::int64_t now_ns) noexcept;
  std::size_t run_search_batch(std::size_t steps) noexcept;
  bool flush_outbox() noexcept;
  bool collect_results() noexcept;
  // Stage-1 thread: a verdict into the list; returns whether it changed.
  bool apply_hold_verdict(const TestedGrasp& checked) noexcept;
  // Stage-1 thread, threaded mode: sends the best unchecked solutions to
  // the lanes with no check outstanding.
  void request_hold_checks() noexcept;
  // Tester thread: one requested hold check, if any; returns whether it ran.
  bool run_hold_check(std::size_t lane_index) noexcept;
  void publish(std::int64_t now_ns) noexcept;
  // Threaded mode only (deterministic slices never restart).
  void restart_search_if_stuck(std::int64_t now_ns) noexcept;
  void run_stage1_loop() noexcept;
  void run_tester_loop(std::size_t lane_index) noexcept;
  void test_one(std::size_t lane_index, const CandidatePreGrasp& candidate) noexcept;
  // Stage-1 thread: tells the idle searches the current target.
  void publish_search_target() noexcept;
  // Tester thread: one batch of the lane's idle search; the best candidate
  // it has, if any, in `candidate`.
  bool run_idle_search(TesterLane& lane, std::size_t lane_index,
                       CandidatePreGrasp& candidate) noexcept;

  OnlinePlannerConfig config_;
  PreGraspSearch& search_;
  std::vector<GraspTester*> testers_;
  const MonotonicClock& clock_;
  LatestValueBox<HandPoseInput>& hand_input_;
  LatestValueBox<SolutionSnapshot>& snapshot_output_;

  // Stage-1 thread state.
  CandidateOutbox outbox_;
  SolutionList solutions_;
  TestedGrasp first_shown_{};
  Pose X_ObjectHandNow_;
  HandPoseInput last_hand_{};
  bool have_hand_input_ = false;
  std::uint64_t target_generation_ = 0;
  std::uint64_t restarts_ = 0;
  // Last restart, or last retarget that moved the hand beyond the
  // target_motion.hpp thresholds from X_ObjectHandAtSearchStart_.
  std::int64_t search_started_ns_ = 0;
  Pose X_ObjectHandAtSearchStart_ = Pose::Identity();
  // target_generation_ then: results for older candidates are for another
  // approach and do not count as a solution for this one.
  std::uint64_t search_start_generation_ = 0;
  bool solution_since_search_start_ = false;
  std::uint64_t snapshot_sequence_ = 0;
  std::uint64_t dropped_reported_ = 0;
  bool started_clock_ = false;
  bool deterministic_thread_begun_ = false;

  std::size_t lanes_in_use_;  // all testers, or 1 in deterministic mode

  // Shared between threads.
  std::vector<std::unique_ptr<TesterLane>> lanes_;
  std::atomic<bool> stop_requested_{false};
  PlannerCounters counters_;

  std::vector<std::unique_ptr<Worker>> workers_;
  std::vector<TestedGrasp> tester_scratch_;  // one per tester thread
  TestedGrasp collected_scratch_{};          // stage-1 thread: results popped here
  std::vector<TestedGrasp> hold_scratch_;    // one per tester thread: a check's grasp
  Executor* executor_ = nullptr;
};

}  // namespace planner::online
