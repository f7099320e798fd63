// The on-line planner's threads and slices (see online_planner.hpp).
#include "planner/online/online_planner.hpp"

#include <algorithm>
#include <cstring>
#include <stdexcept>

#include "planner/online/target_motion.hpp"

namespace planner::online {

namespace {
constexpr auto kRelaxed = std::memory_order_relaxed;

bool same_pose(const RowMajorPose& a, const RowMajorPose& b) noexcept {
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (a[i] != b[i]) {
      return false;
    }
  }
  return true;
}
}  // namespace

class OnlinePlanner::Stage1Worker final : public Worker {
 public:
  explicit Stage1Worker(OnlinePlanner& planner) : planner_(planner) {}
  void run() noexcept override { planner_.run_stage1_loop(); }

 private:
  OnlinePlanner& planner_;
};

class OnlinePlanner::TesterWorker final : public Worker {
 public:
  TesterWorker(OnlinePlanner& planner, std::size_t lane_index)
      : planner_(planner), lane_index_(lane_index) {}
  void run() noexcept override { planner_.run_tester_loop(lane_index_); }

 private:
  OnlinePlanner& planner_;
  std::size_t lane_index_;
};

OnlinePlanner::OnlinePlanner(const OnlinePlannerConfig& config, PreGraspSearch& search,
                             std::span<GraspTester* const> testers, const MonotonicClock& clock,
                             LatestValueBox<HandPoseInput>& hand_input,
                             LatestValueBox<SolutionSnapshot>& snapshot_output,
                             const Pose& initial_X_ObjectHand,
                             std::span<PreGraspSearch* const> idle_searches)
    : config_(config),
      search_(search),
      testers_(testers.begin(), testers.end()),
      clock_(clock),
      hand_input_(hand_input),
      snapshot_output_(snapshot_output),
      outbox_(config.outbox_capacity),
      solutions_(config.max_solutions, config.ranking),
      X_ObjectHandNow_(initial_X_ObjectHand),
      lanes_in_use_(testers.size()),
      tester_scratch_(testers.size()),
      hold_scratch_(testers.size()) {
  solutions_.set_shown_only_held(config.hold_check);
  if (testers_.empty()) {
    throw std::invalid_argument("OnlinePlanner: at least one stage-2 tester is needed");
  }
  for (GraspTester* tester : testers_) {
    if (tester == nullptr) {
      throw std::invalid_argument("OnlinePlanner: null stage-2 tester");
    }
  }
  if (config.slice_period_ns <= 0 || config.stage1_steps_per_batch == 0 ||
      config.candidate_queue_capacity == 0 || config.result_queue_capacity == 0) {
    throw std::invalid_argument(
        "OnlinePlanner: slice period, batch size and queue capacities must be positive");
  }
  if (!idle_searches.empty()) {
    if (idle_searches.size() != testers_.size()) {
      throw std::invalid_argument("OnlinePlanner: give one idle search per tester, or none");
    }
    if (config.idle_search_steps_per_batch == 0 || config.idle_outbox_capacity == 0) {
      throw std::invalid_argument(
          "OnlinePlanner: idle search batch and outbox capacity must be positive");
    }
    for (PreGraspSearch* idle : idle_searches) {
      if (idle == nullptr || idle == &search) {
        throw std::invalid_argument(
            "OnlinePlanner: each idle search must be its own (not null, not stage 1's)");
      }
    }
  }
  lanes_.reserve(testers_.size());
  workers_.reserve(testers_.size() + 1);
  workers_.push_back(std::make_unique<Stage1Worker>(*this));
  for (std::size_t i = 0; i < testers_.size(); ++i) {
    lanes_.push_back(
        std::make_unique<TesterLane>(config.candidate_queue_capacity, config.result_queue_capacity,
                                     idle_searches.empty() ? 1 : config.idle_outbox_capacity));
    lanes_.back()->idle_search = idle_searches.empty() ? nullptr : idle_searches[i];
    workers_.push_back(std::make_unique<TesterWorker>(*this, i));
  }
  search_.retarget(X_ObjectHandNow_);
  // Before their begin_thread, like stage 1: a search set up around the
  // identity would offer pre-grasps around the object's origin.
  for (const auto& lane : lanes_) {
    if (lane->idle_search != nullptr) {
      lane->idle_search->retarget(X_ObjectHandNow_);
    }
  }
}

OnlinePlanner::~OnlinePlanner() {
  stop();
}

bool OnlinePlanner::start(Executor& executor) {
  if (executor_ != nullptr) {
    return false;
  }
  stop_requested_.store(false);
  executor_ = &executor;
  counters_.started_ns.store(clock_.now_ns(), kRelaxed);
  search_started_ns_ = counters_.started_ns.load(kRelaxed);
  X_ObjectHandAtSearchStart_ = X_ObjectHandNow_;
  search_start_generation_ = target_generation_;
  solution_since_search_start_ = false;
  started_clock_ = true;
  publish_search_target();
  for (std::size_t i = 0; i < workers_.size(); ++i) {
    const WorkerRole role = i == 0 ? WorkerRole::kStage1Search : WorkerRole::kStage2Tester;
    const std::size_t index = i == 0 ? 0 : i - 1;
    if (!executor.start(role, index, *workers_[i])) {
      return false;
    }
  }
  return true;
}

void OnlinePlanner::stop() noexcept {
  if (executor_ == nullptr) {
    return;
  }
  stop_requested_.store(true, std::memory_order_release);
  for (const auto& lane : lanes_) {
    lane->wakeups.fetch_add(1, std::memory_order_release);
    lane->wakeups.notify_all();
  }
  executor_->join_all();
  executor_ = nullptr;
  // Results finished after the last slice still count.
  collect_results();
}

void OnlinePlanner::begin_slice(std::int64_t now_ns) noexcept {
  counters_.slices.fetch_add(1, kRelaxed);
  if (const HandPoseInput* hand = hand_input_.read(); hand != nullptr) {
    if (!have_hand_input_ || hand->time_ns != last_hand_.time_ns ||
        !same_pose(hand->X_ObjectHand, last_hand_.X_ObjectHand)) {
      const bool moved =
          !have_hand_input_ || !same_pose(hand->X_ObjectHand, last_hand_.X_ObjectHand);
      const bool wish_changed =
          std::memcmp(&hand->posture_wish, &last_hand_.posture_wish, sizeof(PostureWish)) != 0;
      last_hand_ = *hand;
      have_hand_input_ = true;
      if (wish_changed) {
        // Before the re-target below, so its seeds include the wished posture.
        search_.set_posture_wish(last_hand_.posture_wish);
        if (!moved) {
          publish_search_target();
        }
      }
      if (moved) {
        // The box holds the hand pose itself (solution_snapshot.hpp).
        X_ObjectHandNow_ = from_row_major(last_hand_.X_ObjectHand);
        ++target_generation_;
        outbox_.set_target_generation(target_generation_);
        counters_.retargets.fetch_add(1, kRelaxed);
        search_.retarget(X_ObjectHandNow_);
        publish_search_target();
        const NewApproachThresholds thresholds =
            new_approach_thresholds(last_hand_.position_sigma_m, last_hand_.angle_sigma_rad);
        if (moved_beyond(X_ObjectHandAtSearchStart_, X_ObjectHandNow_, thresholds.translation_m,
                         thresholds.rotation_rad)) {
          X_ObjectHandAtSearchStart_ = X_ObjectHandNow_;
          search_start_generation_ = target_generation_;
          search_started_ns_ = now_ns;
          solution_since_search_start_ = false;
        }
      }
    }
  }
  collect_results();
  solutions_.rerank(X_ObjectHandNow_);
  if (executor_ != nullptr) {
    request_hold_checks();
  }
  publish(now_ns);
}

std::size_t OnlinePlanner::run_search_batch(std::size_t steps) noexcept {
  const std::size_t done = search_.search(steps, outbox_);
  counters_.stage1_steps.fetch_add(done, kRelaxed);
  const std::uint64_t dropped = outbox_.dropped();
  counters_.candidates_dropped.fetch_add(dropped - dropped_reported_, kRelaxed);
  dropped_reported_ = dropped;
  return done;
}

bool OnlinePlanner::flush_outbox() noexcept {
  bool pushed_any = false;
  // Bounded: each pass pushes one candidate or stops; at most the total
  // lane capacity can be pushed.
  while (!outbox_.empty()) {
    // The emptiest lane: a tester with nothing queued gets the best candidate.
    std::size_t best_lane = lanes_in_use_;
    std::size_t best_room = 0;
    for (std::size_t i = 0; i < lanes_in_use_; ++i) {
      const std::size_t room = lanes_[i]->candidates.write_available();
      if (room > best_room) {
        best_room = room;
        best_lane = i;
      }
    }
    if (best_lane == lanes_in_use_) {
      break;  // every lane full: the backlog waits, sorted, in the outbox
    }
    CandidatePreGrasp candidate;
    outbox_.pop_best(candidate);
    TesterLane& lane = *lanes_[best_lane];
    lane.candidates.push(candidate);
    lane.wakeups.fetch_add(1, std::memory_order_release);
    lane.wakeups.notify_one();
    counters_.candidates_queued.fetch_add(1, kRelaxed);
    pushed_any = true;
  }
  return pushed_any;
}

bool OnlinePlanner::collect_results() noexcept {
  bool changed = false;
  for (const auto& lane : lanes_) {
    if (lane->hold_verdicts.pop(collected_scratch_)) {
      lane->hold_outstanding = false;
      changed = apply_hold_verdict(collected_scratch_) || changed;
    }
    // Bounded by the lane's capacity, so a fast tester cannot starve stage 1.
    for (std::size_t i = 0; i < config_.result_queue_capacity; ++i) {
      if (!lane->results.pop(collected_scratch_)) {
        break;
      }
      // Kept either way (re-ranked by distance to the current hand pose), but only
      // a grasp found for the current approach stops its restarts.
      // (With the hold check, only a held one: see apply_hold_verdict.)
      solution_since_search_start_ =
          solution_since_search_start_ ||
          (!config_.hold_check && collected_scratch_.accepted &&
           collected_scratch_.target_generation >= search_start_generation_);
      changed = solutions_.offer(collected_scratch_, X_ObjectHandNow_) || changed;
    }
  }
  return changed;
}

bool OnlinePlanner::apply_hold_verdict(const TestedGrasp& checked) noexcept {
  counters_.stage2_hold_checks.fetch_add(1, kRelaxed);
  if (!checked.held) {
    counters_.stage2_not_held.fetch_add(1, kRelaxed);
  } else if (checked.target_generation >= search_start_generation_) {
    solution_since_search_start_ = true;
  }
  return solutions_.apply_hold_verdict(checked);
}

void OnlinePlanner::request_hold_checks() noexcept {
  if (!config_.hold_check) {
    return;
  }
  for (std::size_t i = 0; i < lanes_in_use_; ++i) {
    TesterLane& lane = *lanes_[i];
    if (lane.hold_outstanding) {
      continue;
    }
    const std::size_t rank = solutions_.next_unchecked();
    if (rank == SolutionList::kNone) {
      return;
    }
    if (!lane.hold_requests.push(solutions_[rank])) {
      continue;  // cannot happen with one outstanding at most; try the next lane
    }
    solutions_.mark_hold_pending(rank);
    lane.hold_outstanding = true;
    lane.wakeups.fetch_add(1, std::memory_order_release);
    lane.wakeups.notify_one();
  }
}

bool OnlinePlanner::run_hold_check(std::size_t lane_index) noexcept {
  TesterLane& lane = *lanes_[lane_index];
  TestedGrasp& grasp = hold_scratch_[lane_index];
  if (!lane.hold_requests.pop(grasp)) {
    return false;
  }
  const std::int64_t start_ns = clock_.now_ns();
  testers_[lane_index]->check_hold(grasp);
  counters_.stage2_busy_ns.fetch_add(
      static_cast<std::uint64_t>(std::max<std::int64_t>(0, clock_.now_ns() - start_ns)), kRelaxed);
  lane.hold_verdicts.push(grasp);  // never full: one check outstanding per lane
  return true;
}

void OnlinePlanner::restart_search_if_stuck(std::int64_t now_ns) noexcept {
  if (config_.restart_without_solution_ns <= 0 || solution_since_search_start_) {
    return;
  }
  if (now_ns - search_started_ns_ >= config_.restart_without_solution_ns) {
    search_.restart();
    ++restarts_;
    publish_search_target();
    search_started_ns_ = now_ns;
    counters_.restarts.fetch_add(1, kRelaxed);
  }
}

void OnlinePlanner::publish(std::int64_t now_ns) noexcept {
  SolutionSnapshot& snapshot = snapshot_output_.writer_slot();
  snapshot.sequence = ++snapshot_sequence_;
  snapshot.planner_heartbeat_ns = now_ns;
  solutions_.fill(snapshot);
  snapshot_output_.publish();
  counters_.snapshots_published.fetch_add(1, kRelaxed);
  const std::size_t shown = solutions_.best_shown();
  if (shown != SolutionList::kNone && counters_.first_solution_ns.load(kRelaxed) < 0) {
    first_shown_ = solutions_[shown];
    counters_.first_solution_ns.store(now_ns, kRelaxed);
  }
}

void OnlinePlanner::run_stage1_loop() noexcept {
  if (!search_.begin_thread()) {
    return;
  }
  while (!stop_requested_.load(std::memory_order_acquire)) {
    const std::int64_t slice_start_ns = clock_.now_ns();
    begin_slice(slice_start_ns);
    const std::int64_t slice_end_ns = slice_start_ns + config_.slice_period_ns;
    // Bounded by the slice deadline (and the stop flag); each batch is bounded
    // by stage1_steps_per_batch.
    while (!stop_requested_.load(std::memory_order_acquire)) {
      run_search_batch(config_.stage1_steps_per_batch);
      flush_outbox();
      const std::int64_t now_ns = clock_.now_ns();
      const bool changed = collect_results();
      // Every batch: a lane freed by a verdict on a solution that has since
      // left the list (which changes nothing) gets its next check too.
      request_hold_checks();
      if (changed) {
        publish(now_ns);  // a new solution is shown at once, not at the next slice
      }
      restart_search_if_stuck(now_ns);
      if (now_ns >= slice_end_ns) {
        break;
      }
    }
  }
  search_.end_thread();
}

void OnlinePlanner::test_one(std::size_t lane_index, const CandidatePreGrasp& candidate) noexcept {
  GraspTester& tester = *testers_[lane_index];
  TestedGrasp& scratch = tester_scratch_[lane_index];
  scratch = TestedGrasp{};
  const std::int64_t test_start_ns = clock_.now_ns();
  const bool accepted = tester.test(candidate, scratch);
  scratch.candidate_id = candidate.id;
  scratch.target_generation = candidate.target_generation;
  scratch.accepted = accepted;
  scratch.tested_at_ns = clock_.now_ns();
  counters_.stage2_busy_ns.fetch_add(
      static_cast<std::uint64_t>(std::max<std::int64_t>(0, scratch.tested_at_ns - test_start_ns)),
      kRelaxed);
  counters_.stage2_closings.fetch_add(1, kRelaxed);
  counters_.stage2_refinement_closings.fetch_add(scratch.refinement_closings, kRelaxed);
  if (scratch.closing_status == ClosingStatus::kStepCapReached ||
      scratch.closing_status == ClosingStatus::kTimeBudgetReached) {
    counters_.stage2_capped.fetch_add(1, kRelaxed);
  }
  if (scratch.closing_status == ClosingStatus::kInvalidStart) {
    counters_.stage2_invalid_start.fetch_add(1, kRelaxed);
  } else if (!accepted && !scratch.force_closure) {
    counters_.stage2_no_force_closure.fetch_add(1, kRelaxed);
  } else if (!accepted && scratch.invalid_posture) {
    counters_.stage2_invalid_posture.fetch_add(1, kRelaxed);
  } else if (!accepted) {
    counters_.stage2_below_threshold.fetch_add(1, kRelaxed);
  }
  if (accepted) {
    counters_.stage2_accepted.fetch_add(1, kRelaxed);
    if (scratch.refined) {
      counters_.stage2_refined_accepted.fetch_add(1, kRelaxed);
    }
    if (!lanes_[lane_index]->results.push(scratch)) {
      counters_.results_dropped.fetch_add(1, kRelaxed);
    }
  }
}

void OnlinePlanner::publish_search_target() noexcept {
  SearchTarget target;
  target.X_ObjectHand = to_row_major(X_ObjectHandNow_);
  target.generation = target_generation_;
  target.restarts = restarts_;
  target.posture_wish = last_hand_.posture_wish;
  for (const auto& lane : lanes_) {
    if (lane->idle_search != nullptr) {
      lane->target.write(target);
    }
  }
}

bool OnlinePlanner::run_idle_search(TesterLane& lane, std::size_t lane_index,
                                    CandidatePreGrasp& candidate) noexcept {
  const SearchTarget* target = lane.target.read();
  if (target == nullptr) {
    return false;
  }
  lane.idle_search->set_posture_wish(target->posture_wish);  // the search ignores repeats
  if (!lane.following || target->generation != lane.followed.generation) {
    lane.idle_search->retarget(from_row_major(target->X_ObjectHand));
    lane.idle_outbox.set_target_generation(target->generation);
  }
  if (lane.following && target->restarts != lane.followed.restarts) {
    lane.idle_search->restart();
  }
  lane.followed = *target;
  lane.following = true;
  const std::size_t steps =
      lane.idle_search->search(config_.idle_search_steps_per_batch, lane.idle_outbox);
  counters_.idle_search_steps.fetch_add(steps, kRelaxed);
  if (!lane.idle_outbox.pop_best(candidate)) {
    return false;
  }
  // Ids from different searches may coincide: the lane in the top byte.
  candidate.id = (candidate.id & ((std::uint64_t{1} << 56) - 1)) |
                 (static_cast<std::uint64_t>(lane_index + 1) << 56);
  return true;
}

void OnlinePlanner::run_tester_loop(std::size_t lane_index) noexcept {
  TesterLane& lane = *lanes_[lane_index];
  GraspTester& tester = *testers_[lane_index];
  if (!tester.begin_thread()) {
    return;
  }
  // An idle search that cannot start leaves the tester as it was.
  const bool idle_search = lane.idle_search != nullptr && lane.idle_search->begin_thread();
  CandidatePreGrasp candidate;
  while (true) {
    // Read the wake-up count before looking at the lane, so a push between
    // the failed pop and the wait is never missed.
    const std::uint64_t wakeups = lane.wakeups.load(std::memory_order_acquire);
    if (stop_requested_.load(std::memory_order_acquire)) {
      break;
    }
    // A hold check first: it decides whether a found grasp is shown.
    if (run_hold_check(lane_index)) {
      continue;
    }
    if (lane.candidates.pop(candidate)) {
      test_one(lane_index, candidate);
      continue;
    }
    if (idle_search) {
      if (run_idle_search(lane, lane_index, candidate)) {
        // Stage 1's candidates first: one that arrived during the batch is
        // tested before this one, which waits in the idle outbox.
        if (stop_requested_.load(std::memory_order_acquire) ||
            lane.candidates.read_available() > 0) {
          lane.idle_outbox.push_back_best(candidate);
          continue;
        }
        counters_.idle_search_closings.fetch_add(1, kRelaxed);
        test_one(lane_index, candidate);
      }
      continue;
    }
    lane.wakeups.wait(wakeups, std::memory_order_acquire);
  }
  if (idle_search) {
    lane.idle_search->end_thread();
  }
  tester.end_thread();
}

void OnlinePlanner::run_deterministic_slice() noexcept {
  lanes_in_use_ = 1;  // everything goes through the first tester
  if (!deterministic_thread_begun_) {
    deterministic_thread_begun_ = true;
    if (!search_.begin_thread() || !testers_[0]->begin_thread()) {
      return;
    }
  }
  const std::int64_t now_ns = clock_.now_ns();
  if (!started_clock_) {
    counters_.started_ns.store(now_ns, kRelaxed);
    started_clock_ = true;
  }
  begin_slice(now_ns);
  // Same batching as the threaded mode, so candidates flow the same way.
  std::size_t remaining = config_.deterministic_stage1_steps;
  while (remaining > 0) {
    const std::size_t batch = std::min(remaining, config_.stage1_steps_per_batch);
    const std::size_t done = run_search_batch(batch);
    flush_outbox();
    remaining -= batch;
    if (done == 0) {
      break;
    }
  }
  CandidatePreGrasp candidate;
  for (std::size_t i = 0; i < config_.deterministic_tests; ++i) {
    if (!lanes_[0]->candidates.pop(candidate)) {
      break;
    }
    test_one(0, candidate);
    flush_outbox();
    if (lanes_[0]->results.write_available() == 0) {
      collect_results();
    }
  }
  if (collect_results()) {
    solutions_.rerank(X_ObjectHandNow_);
  }
  // The hold checks on the calling thread, best-ranked unchecked first.
  for (std::size_t i = 0; config_.hold_check && i < config_.deterministic_hold_checks; ++i) {
    const std::size_t rank = solutions_.next_unchecked();
    if (rank == SolutionList::kNone) {
      break;
    }
    TestedGrasp& grasp = hold_scratch_[0];
    grasp = solutions_[rank];
    testers_[0]->check_hold(grasp);
    apply_hold_verdict(grasp);
  }
  publish(clock_.now_ns());
}

}  // namespace planner::online
