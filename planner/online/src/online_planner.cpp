// The on-line planner's threads and slices (see online_planner.hpp).
#include "planner/online/online_planner.hpp"

#include <algorithm>
#include <stdexcept>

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
  TesterWorker(OnlinePlanner& planner, GraspTester& tester, TestedGrasp& scratch)
      : planner_(planner), tester_(tester), scratch_(scratch) {}
  void run() noexcept override { planner_.run_tester_loop(tester_, scratch_); }

 private:
  OnlinePlanner& planner_;
  GraspTester& tester_;
  TestedGrasp& scratch_;
};

OnlinePlanner::OnlinePlanner(const OnlinePlannerConfig& config, PreGraspSearch& search,
                             std::span<GraspTester* const> testers, const MonotonicClock& clock,
                             LatestValueBox<WristPoseInput>& wrist_input,
                             LatestValueBox<SolutionSnapshot>& snapshot_output,
                             const Pose& initial_X_ObjectWrist)
    : config_(config),
      search_(search),
      testers_(testers.begin(), testers.end()),
      clock_(clock),
      wrist_input_(wrist_input),
      snapshot_output_(snapshot_output),
      outbox_(config.outbox_capacity),
      solutions_(config.max_solutions, config.ranking),
      X_ObjectHandNow_(initial_X_ObjectWrist * config.X_WristHand),
      candidate_queue_(config.candidate_queue_capacity),
      result_queue_(config.result_queue_capacity),
      tester_scratch_(testers.size()) {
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
  workers_.reserve(testers_.size() + 1);
  workers_.push_back(std::make_unique<Stage1Worker>(*this));
  for (std::size_t i = 0; i < testers_.size(); ++i) {
    workers_.push_back(std::make_unique<TesterWorker>(*this, *testers_[i], tester_scratch_[i]));
  }
  search_.retarget(X_ObjectHandNow_);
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
  started_clock_ = true;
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
  tester_wakeups_.fetch_add(1, std::memory_order_release);
  tester_wakeups_.notify_all();
  executor_->join_all();
  executor_ = nullptr;
  // Results finished after the last slice still count.
  collect_results();
}

void OnlinePlanner::begin_slice(std::int64_t now_ns) noexcept {
  counters_.slices.fetch_add(1, kRelaxed);
  if (const WristPoseInput* wrist = wrist_input_.read(); wrist != nullptr) {
    if (!have_wrist_input_ || wrist->time_ns != last_wrist_.time_ns ||
        !same_pose(wrist->X_ObjectWrist, last_wrist_.X_ObjectWrist)) {
      const bool moved =
          !have_wrist_input_ || !same_pose(wrist->X_ObjectWrist, last_wrist_.X_ObjectWrist);
      last_wrist_ = *wrist;
      have_wrist_input_ = true;
      if (moved) {
        X_ObjectHandNow_ = from_row_major(last_wrist_.X_ObjectWrist) * config_.X_WristHand;
        ++target_generation_;
        counters_.retargets.fetch_add(1, kRelaxed);
        search_.retarget(X_ObjectHandNow_);
      }
    }
  }
  collect_results();
  solutions_.rerank(X_ObjectHandNow_);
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
  bool pushed = false;
  CandidatePreGrasp candidate;
  while (outbox_.pop_best(candidate)) {
    candidate.target_generation = target_generation_;
    if (!candidate_queue_.bounded_push(candidate)) {
      outbox_.push_back_best(candidate);  // queue full: it waits, sorted, in the outbox
      break;
    }
    pushed = true;
    counters_.candidates_queued.fetch_add(1, kRelaxed);
  }
  if (pushed) {
    tester_wakeups_.fetch_add(1, std::memory_order_release);
    tester_wakeups_.notify_all();
  }
  return pushed;
}

bool OnlinePlanner::collect_results() noexcept {
  bool changed = false;
  // Bounded: at most the queue's capacity is waiting, plus what testers add
  // meanwhile; cap the drain so a fast tester cannot starve stage 1.
  for (std::size_t i = 0; i < config_.result_queue_capacity; ++i) {
    if (!result_queue_.pop(collected_scratch_)) {
      break;
    }
    changed = solutions_.offer(collected_scratch_, X_ObjectHandNow_) || changed;
  }
  return changed;
}

void OnlinePlanner::publish(std::int64_t now_ns) noexcept {
  SolutionSnapshot& snapshot = snapshot_output_.writer_slot();
  snapshot.sequence = ++snapshot_sequence_;
  snapshot.planner_heartbeat_ns = now_ns;
  solutions_.fill(snapshot);
  snapshot_output_.publish();
  counters_.snapshots_published.fetch_add(1, kRelaxed);
  if (solutions_.size() > 0 && counters_.first_solution_ns.load(kRelaxed) < 0) {
    counters_.first_solution_ns.store(now_ns, kRelaxed);
  }
}

void OnlinePlanner::run_stage1_loop() noexcept {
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
      if (collect_results()) {
        publish(now_ns);  // a new solution is shown at once, not at the next slice
      }
      if (now_ns >= slice_end_ns) {
        break;
      }
    }
  }
}

void OnlinePlanner::test_one(GraspTester& tester, const CandidatePreGrasp& candidate,
                             TestedGrasp& scratch) noexcept {
  scratch = TestedGrasp{};
  const bool accepted = tester.test(candidate, scratch);
  scratch.candidate_id = candidate.id;
  scratch.accepted = accepted;
  scratch.tested_at_ns = clock_.now_ns();
  counters_.stage2_closings.fetch_add(1, kRelaxed);
  if (scratch.closing_status == ClosingStatus::kStepCapReached ||
      scratch.closing_status == ClosingStatus::kTimeBudgetReached) {
    counters_.stage2_capped.fetch_add(1, kRelaxed);
  }
  if (accepted) {
    counters_.stage2_accepted.fetch_add(1, kRelaxed);
    if (!result_queue_.bounded_push(scratch)) {
      counters_.results_dropped.fetch_add(1, kRelaxed);
    }
  }
}

void OnlinePlanner::run_tester_loop(GraspTester& tester, TestedGrasp& scratch) noexcept {
  CandidatePreGrasp candidate;
  while (true) {
    // Read the wake-up count before looking at the queue, so a push between
    // the failed pop and the wait is never missed.
    const std::uint64_t wakeups = tester_wakeups_.load(std::memory_order_acquire);
    if (stop_requested_.load(std::memory_order_acquire)) {
      return;
    }
    if (candidate_queue_.pop(candidate)) {
      test_one(tester, candidate, scratch);
      continue;
    }
    tester_wakeups_.wait(wakeups, std::memory_order_acquire);
  }
}

void OnlinePlanner::run_deterministic_slice() noexcept {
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
    if (!candidate_queue_.pop(candidate)) {
      flush_outbox();
      if (!candidate_queue_.pop(candidate)) {
        break;
      }
    }
    test_one(*testers_[0], candidate, tester_scratch_[0]);
    flush_outbox();
  }
  if (collect_results()) {
    solutions_.rerank(X_ObjectHandNow_);
  }
  publish(clock_.now_ns());
}

}  // namespace planner::online
