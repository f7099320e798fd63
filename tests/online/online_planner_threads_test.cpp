// The on-line planner with real threads: concurrency, never blocking stage 1
// on the testers, a lock-free reader, and clean shutdown under load. Labelled
// `threads` so the TSan preset runs it.
#include <gtest/gtest.h>

#include <array>
#include <atomic>
#include <chrono>
#include <thread>
#include <vector>

#include "fake_stages.hpp"
#include "planner/online/online_planner.hpp"

namespace {

using namespace online_test;
using namespace std::chrono_literals;
using planner::LatestValueBox;
using planner::online::GraspTester;
using planner::online::HandPoseInput;
using planner::online::OnlinePlanner;
using planner::online::OnlinePlannerConfig;
using planner::online::SolutionSnapshot;

TEST(OnlinePlannerThreads, TestersRunConcurrentlyAndSolutionsReachTheReader) {
  FakeSearch search(1, 20);
  std::array<FakeTester, 3> testers{FakeTester(2, 20000), FakeTester(2, 20000),
                                    FakeTester(2, 20000)};
  std::vector<GraspTester*> tester_pointers{&testers[0], &testers[1], &testers[2]};
  SteadyClock clock;
  LatestValueBox<HandPoseInput> hand_box;
  LatestValueBox<SolutionSnapshot> snapshot_box;
  OnlinePlannerConfig config;
  config.slice_period_ns = 20'000'000;
  OnlinePlanner planner(config, search, tester_pointers, clock, hand_box, snapshot_box,
                        wrist_at(0.0));
  ThreadExecutor executor;
  ASSERT_TRUE(planner.start(executor));
  EXPECT_EQ(executor.running(), 4u);

  // The "RT loop": reads snapshots and writes wrist poses, lock-free.
  std::uint64_t last_sequence = 0;
  bool sequence_monotone = true;
  bool saw_solution = false;
  const auto deadline = std::chrono::steady_clock::now() + 400ms;
  int tick = 0;
  while (std::chrono::steady_clock::now() < deadline) {
    if (const SolutionSnapshot* snapshot = snapshot_box.read(); snapshot != nullptr) {
      sequence_monotone = sequence_monotone && snapshot->sequence >= last_sequence;
      last_sequence = snapshot->sequence;
      saw_solution = saw_solution || snapshot->solution_count > 0;
      EXPECT_LE(snapshot->solution_count, planner::online::kMaxSolutions);
    }
    HandPoseInput wrist;
    wrist.X_ObjectHand = planner::to_row_major(wrist_at(0.001 * (tick % 50)));
    wrist.time_ns = ++tick;
    hand_box.write(wrist);
    std::this_thread::sleep_for(2ms);
  }
  planner.stop();
  EXPECT_FALSE(planner.running());
  EXPECT_TRUE(sequence_monotone);
  EXPECT_TRUE(saw_solution);
  const auto counters = planner.counters();
  EXPECT_GT(counters.retargets, 1u);
  EXPECT_GT(counters.slices, 5u);
  std::uint64_t tested = 0;
  std::size_t testers_that_worked = 0;
  for (const FakeTester& tester : testers) {
    tested += tester.tested();
    testers_that_worked += tester.tested() > 0 ? 1 : 0;
  }
  EXPECT_EQ(counters.stage2_closings, tested);
  EXPECT_LE(counters.stage2_closings, counters.candidates_queued);
  EXPECT_GE(testers_that_worked, 2u);
}

// The hold check across threads: stage 1 asks two testers for checks
// while they also close candidates, verdicts come back on their own lanes,
// and the reader never sees a grasp that dropped.
TEST(OnlinePlannerThreads, HoldCheckedSolutionsOnlyReachTheReader) {
  FakeSearch search(3, 20);
  std::array<FakeTester, 2> testers{FakeTester(2, 20000), FakeTester(2, 20000)};
  std::vector<GraspTester*> tester_pointers{&testers[0], &testers[1]};
  SteadyClock clock;
  LatestValueBox<HandPoseInput> hand_box;
  LatestValueBox<SolutionSnapshot> snapshot_box;
  OnlinePlannerConfig config;
  config.slice_period_ns = 20'000'000;
  config.hold_check = true;
  OnlinePlanner planner(config, search, tester_pointers, clock, hand_box, snapshot_box,
                        wrist_at(0.0));
  ThreadExecutor executor;
  ASSERT_TRUE(planner.start(executor));
  std::size_t shown = 0;
  std::size_t shown_dropping = 0;
  // At least 400 ms, and on a loaded machine until a hold check has dropped
  // a grasp (at most 10 s): the claim needs one drop to be tested.
  const auto start = std::chrono::steady_clock::now();
  while (
      std::chrono::steady_clock::now() < start + 400ms ||
      (planner.counters().stage2_not_held == 0 && std::chrono::steady_clock::now() < start + 10s)) {
    if (const SolutionSnapshot* snapshot = snapshot_box.read(); snapshot != nullptr) {
      for (std::uint32_t i = 0; i < snapshot->solution_count; ++i) {
        ++shown;
        shown_dropping += FakeTester::fake_holds(snapshot->solutions[i].epsilon) ? 0 : 1;
      }
    }
    std::this_thread::sleep_for(2ms);
  }
  planner.stop();
  EXPECT_GT(shown, 0u);
  EXPECT_EQ(shown_dropping, 0u);
  const auto counters = planner.counters();
  EXPECT_EQ(counters.stage2_hold_checks, testers[0].hold_checks() + testers[1].hold_checks());
  if (counters.stage2_not_held == 0) {
    // Seen twice in full ctest runs on 2 busy cores (it passes alone).
    GTEST_SKIP() << "no hold check dropped a grasp within 10 s (" << counters.stage2_hold_checks
                 << " checks): the claim was not exercised on this loaded machine";
  }
  EXPECT_LT(counters.stage2_hold_checks, counters.stage2_accepted);
}

// Stage 1 restarts while the testers reject everything, at the configured
// period, and never once a solution has come for the current target.
TEST(OnlinePlannerThreads, StageOneRestartsOnlyWhileNothingIsAccepted) {
  for (const bool testers_accept : {false, true}) {
    FakeSearch search(3, 20);
    // accept_every 1: every candidate accepted; a huge one: none (ids stay small).
    FakeTester tester(testers_accept ? 1 : 1'000'000'000, 2000);
    std::vector<GraspTester*> tester_pointers{&tester};
    SteadyClock clock;
    LatestValueBox<HandPoseInput> hand_box;
    LatestValueBox<SolutionSnapshot> snapshot_box;
    OnlinePlannerConfig config;
    config.slice_period_ns = 20'000'000;
    // Accepting: a long period, so a slow first acceptance (TSan, a loaded
    // machine) cannot fire a restart before it.
    config.restart_without_solution_ns = testers_accept ? 200'000'000 : 50'000'000;
    OnlinePlanner planner(config, search, tester_pointers, clock, hand_box, snapshot_box,
                          wrist_at(0.0));
    ThreadExecutor executor;
    const auto started = std::chrono::steady_clock::now();
    ASSERT_TRUE(planner.start(executor));
    std::this_thread::sleep_for(400ms);
    planner.stop();
    const double ran_s =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
    const auto counters = planner.counters();
    EXPECT_EQ(counters.restarts, search.restarts());
    if (testers_accept) {
      EXPECT_GT(counters.stage2_accepted, 0u);
      EXPECT_EQ(search.restarts(), 0u);
    } else {
      EXPECT_EQ(counters.stage2_accepted, 0u);
      EXPECT_GE(search.restarts(), 3u);  // 400 ms / 50 ms, allowing for a loaded machine
      // Never faster than the period.
      EXPECT_LE(static_cast<double>(search.restarts()), ran_s / 0.05 + 1.0);
    }
  }
}

// Tracker noise (a jitter within 1 mm, a retarget every slice) is not a new
// approach: the restart timer keeps running.
TEST(OnlinePlannerThreads, StageOneRestartsWhileTheWristOnlyJitters) {
  FakeSearch search(4, 20);
  FakeTester tester(1'000'000'000, 2000);  // accepts nothing
  std::vector<GraspTester*> tester_pointers{&tester};
  SteadyClock clock;
  LatestValueBox<HandPoseInput> hand_box;
  LatestValueBox<SolutionSnapshot> snapshot_box;
  OnlinePlannerConfig config;
  config.slice_period_ns = 10'000'000;
  config.restart_without_solution_ns = 50'000'000;
  OnlinePlanner planner(config, search, tester_pointers, clock, hand_box, snapshot_box,
                        wrist_at(0.0));
  ThreadExecutor executor;
  ASSERT_TRUE(planner.start(executor));
  const auto deadline = std::chrono::steady_clock::now() + 400ms;
  for (int tick = 0; std::chrono::steady_clock::now() < deadline; ++tick) {
    HandPoseInput wrist;
    wrist.X_ObjectHand = planner::to_row_major(wrist_at(0.0001 * (tick % 10)));
    wrist.time_ns = tick + 1;
    hand_box.write(wrist);
    std::this_thread::sleep_for(5ms);
  }
  planner.stop();
  const auto counters = planner.counters();
  EXPECT_GT(counters.retargets, 5u);
  EXPECT_GE(search.restarts(), 3u);
}

TEST(OnlinePlannerThreads, StageOneNeverWaitsForStuckTesters) {
  FakeSearch search(2, 5);
  BlockingTester stuck;
  std::array<GraspTester*, 1> testers{&stuck};
  SteadyClock clock;
  LatestValueBox<HandPoseInput> hand_box;
  LatestValueBox<SolutionSnapshot> snapshot_box;
  OnlinePlannerConfig config;
  config.slice_period_ns = 10'000'000;
  OnlinePlanner planner(config, search, testers, clock, hand_box, snapshot_box, wrist_at(0));
  ThreadExecutor executor;
  ASSERT_TRUE(planner.start(executor));
  ASSERT_TRUE(wait_until([&] { return stuck.entered() > 0; }));
  const auto before = planner.counters();
  std::this_thread::sleep_for(100ms);
  const auto after = planner.counters();
  EXPECT_GT(after.stage1_steps, before.stage1_steps);
  EXPECT_GT(after.slices, before.slices);
  EXPECT_GT(after.snapshots_published, before.snapshots_published);
  EXPECT_GT(after.candidates_dropped, before.candidates_dropped);  // the worst are dropped
  stuck.release();
  planner.stop();
}

TEST(OnlinePlannerThreads, ShutsDownPromptlyUnderLoad) {
  for (int round = 0; round < 5; ++round) {
    FakeSearch search(static_cast<std::uint64_t>(round), 2);
    std::array<FakeTester, 2> testers{FakeTester(3, 50000), FakeTester(3, 50000)};
    std::vector<GraspTester*> tester_pointers{&testers[0], &testers[1]};
    SteadyClock clock;
    LatestValueBox<HandPoseInput> hand_box;
    LatestValueBox<SolutionSnapshot> snapshot_box;
    OnlinePlannerConfig config;
    OnlinePlanner planner(config, search, tester_pointers, clock, hand_box, snapshot_box,
                          wrist_at(0));
    ThreadExecutor executor;
    ASSERT_TRUE(planner.start(executor));
    std::this_thread::sleep_for(std::chrono::milliseconds(10 * round));
    const auto stop_begin = std::chrono::steady_clock::now();
    planner.stop();
    const auto stop_time = std::chrono::steady_clock::now() - stop_begin;
    EXPECT_LT(stop_time, 500ms);
    EXPECT_FALSE(planner.running());
  }
}

TEST(OnlinePlannerThreads, DestructorStopsARunningPlanner) {
  FakeSearch search(4);
  FakeTester tester(2, 1000);
  std::array<GraspTester*, 1> testers{&tester};
  SteadyClock clock;
  LatestValueBox<HandPoseInput> hand_box;
  LatestValueBox<SolutionSnapshot> snapshot_box;
  ThreadExecutor executor;
  {
    OnlinePlanner planner(OnlinePlannerConfig{}, search, testers, clock, hand_box, snapshot_box,
                          wrist_at(0));
    ASSERT_TRUE(planner.start(executor));
    std::this_thread::sleep_for(20ms);
  }
  EXPECT_GT(tester.tested(), 0u);
}

}  // namespace
