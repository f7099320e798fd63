// Which target a tested grasp was for: results carry their candidate's target
// generation, and only one found for the current approach (no move beyond
// the target_motion.hpp thresholds since) counts as a solution for it, the
// flag that stops stage-1 restarts. Solutions for older targets stay listed.
#include <gtest/gtest.h>

#include <array>
#include <cstddef>
#include <cstdint>

#include "fake_stages.hpp"
#include "planner/online/online_planner.hpp"

namespace {

using namespace online_test;
using planner::LatestValueBox;
using planner::online::GraspTester;
using planner::online::HandPoseInput;
using planner::online::OnlinePlanner;
using planner::online::OnlinePlannerConfig;
using planner::online::SolutionSnapshot;

// Emits the candidates asked for with emit() at its next search() call,
// nothing otherwise, so a test knows which target each was found for.
class BurstSearch final : public planner::online::PreGraspSearch {
 public:
  void retarget(const Pose& X_ObjectHand) noexcept override { target_ = X_ObjectHand; }
  void restart() noexcept override {}
  std::size_t search(std::size_t max_steps, CandidateOutbox& outbox) noexcept override {
    for (; pending_ > 0; --pending_) {
      CandidatePreGrasp candidate;
      candidate.set_X_ObjectHand(target_);
      candidate.dof_count = 4;
      candidate.id = ++next_id_;
      candidate.dofs_rad[0] = 0.1 * static_cast<double>(candidate.id);  // no two alike
      candidate.energy = static_cast<double>(candidate.id);             // found first, tested first
      outbox.push(candidate);
    }
    return max_steps;
  }
  void emit(std::size_t count) { pending_ = count; }

 private:
  Pose target_ = Pose::Identity();
  std::size_t pending_ = 0;
  std::uint64_t next_id_ = 0;
};

// One test per slice, every candidate accepted.
struct OneTestPerSliceRig {
  explicit OneTestPerSliceRig(std::size_t candidate_queue_capacity)
      : planner(config(candidate_queue_capacity), search, testers, clock, hand_box, snapshot_box,
                wrist_at(0.0)) {}
  static OnlinePlannerConfig config(std::size_t candidate_queue_capacity) {
    OnlinePlannerConfig config;
    config.candidate_queue_capacity = candidate_queue_capacity;
    config.deterministic_tests = 1;
    return config;
  }
  void move_wrist_to(double x_m) {
    HandPoseInput wrist;
    wrist.X_ObjectHand = planner::to_row_major(wrist_at(x_m));
    wrist.time_ns = ++wrist_time_ns;
    hand_box.write(wrist);
  }
  void run_slice() {
    planner.run_deterministic_slice();
    clock.advance_ns(200'000'000);
  }

  BurstSearch search;
  FakeTester tester{1};
  std::array<GraspTester*, 1> testers{&tester};
  ManualClock clock;
  LatestValueBox<HandPoseInput> hand_box;
  LatestValueBox<SolutionSnapshot> snapshot_box;
  OnlinePlanner planner;
  std::int64_t wrist_time_ns = 0;
};

TEST(TargetGeneration, AnAcceptanceQueuedBeforeANewApproachIsNoSolutionForIt) {
  OneTestPerSliceRig rig(2);
  rig.move_wrist_to(0.0);
  rig.search.emit(3);
  rig.run_slice();  // tests #1; #2 and #3 wait in the tester's lane
  ASSERT_TRUE(rig.planner.has_solution_for_current_target());
  rig.move_wrist_to(0.05);  // a new approach
  rig.run_slice();          // tests #2, found for the old target
  EXPECT_FALSE(rig.planner.has_solution_for_current_target());
  EXPECT_EQ(rig.planner.solution_count(), 2u);  // still listed, re-ranked
  rig.search.emit(1);
  rig.run_slice();  // tests #3, the last old one
  EXPECT_FALSE(rig.planner.has_solution_for_current_target());
  rig.run_slice();  // tests #4, found for the new target
  EXPECT_TRUE(rig.planner.has_solution_for_current_target());
  EXPECT_EQ(rig.planner.solution_count(), 4u);
}

TEST(TargetGeneration, CandidatesWaitingInTheOutboxKeepTheTargetTheyWereFoundFor) {
  OneTestPerSliceRig rig(1);
  rig.move_wrist_to(0.0);
  rig.search.emit(3);
  rig.run_slice();  // tests #1; #2 in the lane, #3 in the outbox
  rig.move_wrist_to(0.05);
  rig.run_slice();  // tests #2; #3 moves to the lane after the new approach
  rig.run_slice();  // tests #3
  EXPECT_FALSE(rig.planner.has_solution_for_current_target());
  ASSERT_EQ(rig.planner.solution_count(), 3u);
  std::array<std::uint64_t, 4> generation_of_id{};
  for (std::size_t rank = 0; rank < rig.planner.solution_count(); ++rank) {
    const auto& solution = rig.planner.solution(rank);
    generation_of_id[solution.candidate_id] = solution.target_generation;
  }
  EXPECT_EQ(generation_of_id[1], generation_of_id[3]);
}

TEST(TargetGeneration, AResultStillCountsAfterTheWristOnlyJitters) {
  OneTestPerSliceRig rig(2);
  rig.move_wrist_to(0.0);
  rig.search.emit(2);
  rig.run_slice();  // tests #1; #2 waits
  rig.move_wrist_to(0.05);
  rig.search.emit(2);
  rig.run_slice();  // tests #2 (old target); #3 and #4 wait
  ASSERT_FALSE(rig.planner.has_solution_for_current_target());
  rig.move_wrist_to(0.051);  // tracker noise: a retarget, not a new approach
  rig.run_slice();           // tests #3, queued before the retarget
  EXPECT_TRUE(rig.planner.has_solution_for_current_target());
  EXPECT_EQ(rig.planner.counters().retargets, 3u);
}

}  // namespace
