// The testers' idle searches (OnlinePlanner's idle_searches): a tester with
// nothing from stage 1 tests what its own search finds, follows stage 1's
// target and restarts, and still stops promptly. Labelled `threads` so the
// TSan preset runs it.
#include <gtest/gtest.h>

#include <array>
#include <chrono>
#include <stdexcept>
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
using planner::online::PreGraspSearch;
using planner::online::SolutionSnapshot;

// A stage 1 that never finds anything: every candidate tested must then come
// from the testers' own searches.
constexpr std::size_t kNever = std::size_t{1} << 62;

// What every test's planner is wired to; the planner itself is made in the
// test (it must be destroyed before these).
class IdleSearch : public ::testing::Test {
 protected:
  SteadyClock clock;
  LatestValueBox<HandPoseInput> hand_box;
  LatestValueBox<SolutionSnapshot> snapshot_box;
  ThreadExecutor executor;
};

OnlinePlannerConfig fast_slices() {
  OnlinePlannerConfig config;
  config.slice_period_ns = 5'000'000;
  return config;
}

TEST_F(IdleSearch, AStarvedTesterTestsWhatItsOwnSearchFinds) {
  FakeSearch stage1(1, kNever);
  std::array<FakeSearch, 2> idle{FakeSearch(11, 5), FakeSearch(12, 5)};
  std::array<FakeTester, 2> testers{FakeTester(1), FakeTester(1)};
  std::vector<GraspTester*> tester_pointers{&testers[0], &testers[1]};
  std::vector<PreGraspSearch*> idle_pointers{&idle[0], &idle[1]};
  OnlinePlanner planner(fast_slices(), stage1, tester_pointers, clock, hand_box, snapshot_box,
                        wrist_at(0.0), idle_pointers);
  ASSERT_TRUE(planner.start(executor));
  EXPECT_TRUE(wait_until([&] {
    const SolutionSnapshot* snapshot = snapshot_box.read();
    return snapshot != nullptr && snapshot->solution_count > 0;
  }));
  EXPECT_TRUE(wait_until([&] { return testers[0].tested() > 0 && testers[1].tested() > 0; }));
  planner.stop();
  const auto counters = planner.counters();
  EXPECT_GT(counters.idle_search_steps, 0u);
  EXPECT_GT(counters.idle_search_closings, 0u);
  EXPECT_EQ(counters.candidates_queued, 0u);  // stage 1 found nothing
  EXPECT_EQ(counters.stage2_closings, counters.idle_search_closings);
  EXPECT_EQ(counters.stage2_closings, testers[0].tested() + testers[1].tested());
  ASSERT_GT(planner.solution_count(), 0u);
  // Every solution's candidate id carries its lane (1 or 2) in the top byte.
  for (std::size_t rank = 0; rank < planner.solution_count(); ++rank) {
    const std::uint64_t lane = planner.solution(rank).candidate_id >> 56;
    EXPECT_TRUE(lane == 1 || lane == 2) << rank;
  }
}

TEST_F(IdleSearch, WithoutIdleSearchesAStarvedTesterTestsNothing) {
  FakeSearch stage1(1, kNever);
  FakeTester tester(1);
  std::vector<GraspTester*> tester_pointers{&tester};
  OnlinePlanner planner(fast_slices(), stage1, tester_pointers, clock, hand_box, snapshot_box,
                        wrist_at(0.0));
  ASSERT_TRUE(planner.start(executor));
  std::this_thread::sleep_for(50ms);
  planner.stop();
  EXPECT_EQ(tester.tested(), 0u);
  EXPECT_EQ(planner.counters().idle_search_steps, 0u);
}

TEST_F(IdleSearch, FollowsTheWristAndStageOnesRestarts) {
  FakeSearch stage1(1, kNever);
  FakeSearch idle(11, 5);
  FakeTester never_accepts(kNever);
  std::vector<GraspTester*> tester_pointers{&never_accepts};
  std::vector<PreGraspSearch*> idle_pointers{&idle};
  OnlinePlannerConfig config = fast_slices();
  config.restart_without_solution_ns = 10'000'000;
  OnlinePlanner planner(config, stage1, tester_pointers, clock, hand_box, snapshot_box,
                        wrist_at(0.0), idle_pointers);
  ASSERT_TRUE(planner.start(executor));
  // Restarts are followed only once the first target was: both have happened.
  ASSERT_TRUE(wait_until([&] { return idle.restarts() >= 2; }));
  const std::uint64_t retargets_before_move = idle.retargets();
  HandPoseInput moved;
  moved.time_ns = clock.now_ns();
  moved.X_ObjectHand = planner::to_row_major(wrist_at(0.1));
  hand_box.write(moved);
  EXPECT_TRUE(wait_until([&] { return idle.retargets() > retargets_before_move; }));
  planner.stop();
  // Stopped and joined: the idle search's target is safe to read.
  EXPECT_NEAR(idle.target().translation().x(), 0.1, 1e-12);
  EXPECT_NEAR(stage1.target().translation().x(), 0.1, 1e-12);
  // Restarts published between two idle batches coalesce into one.
  EXPECT_GE(planner.counters().restarts, 2u);
  EXPECT_LE(idle.restarts(), planner.counters().restarts);
}

TEST_F(IdleSearch, StopReturnsPromptlyWhileTestersSearch) {
  FakeSearch stage1(1, kNever);
  FakeSearch idle(11, 1);
  FakeTester busy(kNever, 20000);
  std::vector<GraspTester*> tester_pointers{&busy};
  std::vector<PreGraspSearch*> idle_pointers{&idle};
  OnlinePlanner planner(fast_slices(), stage1, tester_pointers, clock, hand_box, snapshot_box,
                        wrist_at(0.0), idle_pointers);
  ASSERT_TRUE(planner.start(executor));
  ASSERT_TRUE(wait_until([&] { return busy.tested() > 10; }));
  const auto stop_start = std::chrono::steady_clock::now();
  planner.stop();
  EXPECT_LT(std::chrono::steady_clock::now() - stop_start, 500ms);
  EXPECT_FALSE(planner.running());
}

TEST_F(IdleSearch, OneIdleSearchPerTesterAndNeverStageOnesOwn) {
  FakeSearch stage1(1);
  FakeSearch idle(2);
  std::array<FakeTester, 2> testers{FakeTester(1), FakeTester(1)};
  std::vector<GraspTester*> two_testers{&testers[0], &testers[1]};
  const std::vector<PreGraspSearch*> one{&idle};
  EXPECT_THROW(OnlinePlanner(fast_slices(), stage1, two_testers, clock, hand_box, snapshot_box,
                             wrist_at(0.0), one),
               std::invalid_argument);
  const std::vector<PreGraspSearch*> shared{&idle, &stage1};
  EXPECT_THROW(OnlinePlanner(fast_slices(), stage1, two_testers, clock, hand_box, snapshot_box,
                             wrist_at(0.0), shared),
               std::invalid_argument);
  const std::vector<PreGraspSearch*> with_null{&idle, nullptr};
  EXPECT_THROW(OnlinePlanner(fast_slices(), stage1, two_testers, clock, hand_box, snapshot_box,
                             wrist_at(0.0), with_null),
               std::invalid_argument);
}

}  // namespace
