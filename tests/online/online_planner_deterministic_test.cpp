// The on-line planner in deterministic mode (one thread, fixed seed), driven
// by fake stages: slices, re-targeting, ranking, dropping and publication.
#include <gtest/gtest.h>

#include <array>
#include <vector>

#include "fake_stages.hpp"
#include "planner/online/online_planner.hpp"
#include "test_support/allocation_counter.hpp"

namespace {

using namespace online_test;
using planner::LatestValueBox;
using planner::online::GraspTester;
using planner::online::HandPoseInput;
using planner::online::OnlinePlanner;
using planner::online::OnlinePlannerConfig;
using planner::online::SolutionSnapshot;

Pose wrist_at_xyz(double x_m, double y_m, double z_m) {
  Pose X_ObjectWrist = Pose::Identity();
  X_ObjectWrist.translation() = Vector3(x_m, y_m, z_m);
  return X_ObjectWrist;
}

struct SeededPlannerRig {
  explicit SeededPlannerRig(std::uint64_t seed, OnlinePlannerConfig config = {})
      : search(seed),
        planner(config, search, testers, clock, hand_box, snapshot_box, wrist_at_xyz(0, 0, -0.15)) {
  }
  FakeSearch search;
  FakeTester tester{2};
  std::array<GraspTester*, 1> testers{&tester};
  ManualClock clock;
  LatestValueBox<HandPoseInput> hand_box;
  LatestValueBox<SolutionSnapshot> snapshot_box;
  OnlinePlanner planner;

  void run_slices(int count) {
    for (int i = 0; i < count; ++i) {
      planner.run_deterministic_slice();
      clock.advance_ns(200'000'000);
    }
  }
};

TEST(OnlinePlannerDeterministic, PublishesSolutionsTheTesterAccepted) {
  SeededPlannerRig rig(7);
  rig.run_slices(5);
  const SolutionSnapshot* snapshot = rig.snapshot_box.read();
  ASSERT_NE(snapshot, nullptr);
  EXPECT_GT(snapshot->solution_count, 0u);
  EXPECT_LE(snapshot->solution_count, planner::online::kMaxSolutions);
  const auto counters = rig.planner.counters();
  EXPECT_EQ(counters.stage2_closings, rig.tester.tested());
  EXPECT_GT(counters.stage2_accepted, 0u);
  EXPECT_LT(counters.stage2_accepted, counters.stage2_closings);  // the fake rejects half
  EXPECT_EQ(counters.slices, 5u);
  EXPECT_GE(counters.first_solution_ns, counters.started_ns);
}

TEST(OnlinePlannerDeterministic, SameSeedGivesTheSameSnapshots) {
  SeededPlannerRig first(42);
  SeededPlannerRig second(42);
  first.run_slices(6);
  second.run_slices(6);
  const SolutionSnapshot* a = first.snapshot_box.read();
  const SolutionSnapshot* b = second.snapshot_box.read();
  ASSERT_NE(a, nullptr);
  ASSERT_NE(b, nullptr);
  ASSERT_EQ(a->solution_count, b->solution_count);
  ASSERT_GT(a->solution_count, 0u);
  for (std::uint32_t i = 0; i < a->solution_count; ++i) {
    EXPECT_EQ(a->solutions[i].solution_id, b->solutions[i].solution_id);
    EXPECT_EQ(a->solutions[i].X_ObjectHand, b->solutions[i].X_ObjectHand);
    EXPECT_EQ(a->solutions[i].closed_dofs_rad, b->solutions[i].closed_dofs_rad);
  }
}

TEST(OnlinePlannerDeterministic, DifferentSeedsGiveDifferentSolutions) {
  SeededPlannerRig first(1);
  SeededPlannerRig second(2);
  first.run_slices(4);
  second.run_slices(4);
  const SolutionSnapshot* a = first.snapshot_box.read();
  const SolutionSnapshot* b = second.snapshot_box.read();
  ASSERT_TRUE(a != nullptr && b != nullptr && a->solution_count > 0 && b->solution_count > 0);
  EXPECT_NE(a->solutions[0].X_ObjectHand, b->solutions[0].X_ObjectHand);
}

TEST(OnlinePlannerDeterministic, ReadsTheHandPoseAtEverySliceAndRetargetsTheSearchToIt) {
  SeededPlannerRig rig(3);
  rig.run_slices(1);
  EXPECT_EQ(rig.search.retargets(), 1u);  // the initial pose, at construction
  Pose X_ObjectHand = wrist_at_xyz(0.3, 0.0, -0.1);
  X_ObjectHand.rotate(Eigen::AngleAxisd(0.3, Vector3::UnitY()));
  HandPoseInput hand;
  hand.X_ObjectHand = planner::to_row_major(X_ObjectHand);
  hand.time_ns = 5;
  rig.hand_box.write(hand);
  rig.run_slices(1);
  EXPECT_EQ(rig.search.retargets(), 2u);
  EXPECT_TRUE(rig.search.target().isApprox(X_ObjectHand, 1e-12));  // as it came, no mounting
  rig.run_slices(2);  // no new wrist pose: no re-target
  EXPECT_EQ(rig.search.retargets(), 2u);
  EXPECT_EQ(rig.planner.counters().retargets, 1u);
}

TEST(OnlinePlannerDeterministic, RerankPutsSolutionsNearTheNewWristFirst) {
  OnlinePlannerConfig config;
  config.deterministic_tests = 8;
  SeededPlannerRig rig(11, config);
  rig.run_slices(3);  // solutions around x = 0
  HandPoseInput wrist;
  wrist.X_ObjectHand = planner::to_row_major(wrist_at_xyz(0.2, 0.0, -0.15));
  wrist.time_ns = 1;
  rig.hand_box.write(wrist);
  rig.run_slices(4);  // now also solutions around x = 0.2
  const SolutionSnapshot* snapshot = rig.snapshot_box.read();
  ASSERT_NE(snapshot, nullptr);
  ASSERT_GT(snapshot->solution_count, 1u);
  // The best-ranked solution was found around the new wrist pose.
  EXPECT_NEAR(snapshot->solutions[0].X_ObjectHand[3], 0.2, 0.021);
}

TEST(OnlinePlannerDeterministic, FullQueueDropsTheWorstAndStageOneKeepsGoing) {
  OnlinePlannerConfig config;
  config.deterministic_tests = 0;  // testers never consume
  config.candidate_queue_capacity = 4;
  config.outbox_capacity = 5;
  SeededPlannerRig rig(5, config);
  rig.run_slices(3);  // 600 steps, 60 candidates; room for 4 + 5
  const auto counters = rig.planner.counters();
  EXPECT_EQ(counters.stage1_steps, 600u);
  EXPECT_EQ(counters.candidates_queued, 4u);
  EXPECT_EQ(counters.candidates_dropped, 60u - 4u - 5u);
  EXPECT_EQ(counters.stage2_closings, 0u);
}

TEST(OnlinePlannerDeterministic, SnapshotSequenceAndHeartbeatAdvance) {
  SeededPlannerRig rig(9);
  rig.run_slices(1);
  const SolutionSnapshot* first = rig.snapshot_box.read();
  ASSERT_NE(first, nullptr);
  const std::uint64_t first_sequence = first->sequence;
  const std::int64_t first_heartbeat = first->planner_heartbeat_ns;
  rig.run_slices(1);
  const SolutionSnapshot* second = rig.snapshot_box.read();
  ASSERT_NE(second, nullptr);
  EXPECT_GT(second->sequence, first_sequence);
  EXPECT_GT(second->planner_heartbeat_ns, first_heartbeat);
}

TEST(OnlinePlannerDeterministic, SlicesAllocateNothingAfterConstruction) {
  SeededPlannerRig rig(13);
  rig.run_slices(1);  // lets the lock-free queues touch their pools once
  test_support::AllocationScope scope;
  rig.run_slices(10);
  EXPECT_EQ(scope.allocations(), 0u);
}

OnlinePlannerConfig with_hold_check() {
  OnlinePlannerConfig config;
  config.hold_check = true;
  return config;
}

// Issue 15: the user is shown only grasps the hold check passed; one that
// drops leaves the list; a check is asked for only on solutions about to
// be shown (at most deterministic_hold_checks per slice), not on all.
TEST(OnlinePlannerDeterministic, HoldCheckShowsOnlyGraspsThatHeld) {
  SeededPlannerRig rig(7, with_hold_check());
  std::size_t shown = 0;
  for (int slice = 0; slice < 20; ++slice) {
    rig.run_slices(1);
    const SolutionSnapshot* snapshot = rig.snapshot_box.read();
    ASSERT_NE(snapshot, nullptr);
    for (std::uint32_t i = 0; i < snapshot->solution_count; ++i) {
      EXPECT_TRUE(FakeTester::fake_holds(snapshot->solutions[i].epsilon))
          << "slice " << slice << " shows a grasp that dropped";
    }
    shown += snapshot->solution_count;
  }
  EXPECT_GT(shown, 0u);
  const auto counters = rig.planner.counters();
  EXPECT_EQ(counters.stage2_hold_checks, rig.tester.hold_checks());
  EXPECT_LE(counters.stage2_hold_checks, 20u);  // one per slice
  EXPECT_GT(counters.stage2_not_held, 0u);
  EXPECT_LT(counters.stage2_not_held, counters.stage2_hold_checks);
  EXPECT_LT(counters.stage2_hold_checks, counters.stage2_accepted);
  const auto& first = rig.planner.first_shown();
  EXPECT_TRUE(first.hold_checked && first.held);
}

// The same fake without the check shows grasps that drop: the rule above
// is not one every grasp passes anyway.
TEST(OnlinePlannerDeterministic, WithoutHoldCheckGraspsThatDropAreShown) {
  SeededPlannerRig rig(7);
  rig.run_slices(20);
  const SolutionSnapshot* snapshot = rig.snapshot_box.read();
  ASSERT_NE(snapshot, nullptr);
  std::size_t dropping = 0;
  for (std::uint32_t i = 0; i < snapshot->solution_count; ++i) {
    dropping += FakeTester::fake_holds(snapshot->solutions[i].epsilon) ? 0 : 1;
  }
  EXPECT_GT(dropping, 0u);
  EXPECT_EQ(rig.planner.counters().stage2_hold_checks, 0u);
}

TEST(OnlinePlannerDeterministic, HoldCheckedSlicesAllocateNothingAfterConstruction) {
  SeededPlannerRig rig(13, with_hold_check());
  rig.run_slices(1);
  test_support::AllocationScope scope;
  rig.run_slices(10);
  EXPECT_EQ(scope.allocations(), 0u);
  EXPECT_GT(rig.planner.counters().stage2_hold_checks, 0u);
}

}  // namespace
