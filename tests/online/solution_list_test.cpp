// SolutionList: up to K solutions, scored by quality and distance from the
// user's hand, re-ranked as the hand moves.
#include "planner/online/solution_list.hpp"

#include <gtest/gtest.h>

namespace {

using planner::Pose;
using planner::Vector3;
using planner::online::SolutionList;
using planner::online::SolutionRanking;
using planner::online::TestedGrasp;

Pose hand_at(double x_m, double y_m) {
  Pose X_ObjectHand = Pose::Identity();
  X_ObjectHand.translation() = Vector3(x_m, y_m, 0.0);
  return X_ObjectHand;
}

TestedGrasp grasp_at(double x_m, double epsilon) {
  TestedGrasp grasp;
  grasp.solution.X_ObjectHand = planner::to_row_major(hand_at(x_m, 0.0));
  grasp.solution.epsilon = epsilon;
  grasp.accepted = true;
  return grasp;
}

TEST(SolutionList, KeepsAtMostCapacityAndDropsTheLowestScore) {
  SolutionList list(2, SolutionRanking{});
  EXPECT_TRUE(list.offer(grasp_at(0.00, 0.1), hand_at(0, 0)));
  EXPECT_TRUE(list.offer(grasp_at(0.02, 0.1), hand_at(0, 0)));
  EXPECT_TRUE(list.offer(grasp_at(0.01, 0.1), hand_at(0, 0)));   // beats the 20 mm one
  EXPECT_FALSE(list.offer(grasp_at(0.04, 0.1), hand_at(0, 0)));  // worse than both
  ASSERT_EQ(list.size(), 2u);
  EXPECT_DOUBLE_EQ(list[0].solution.X_ObjectHand[3], 0.00);
  EXPECT_DOUBLE_EQ(list[1].solution.X_ObjectHand[3], 0.01);
}

TEST(SolutionList, RerankPutsTheSolutionNearestTheHandFirst) {
  SolutionList list(4, SolutionRanking{});
  list.offer(grasp_at(0.00, 0.1), hand_at(0, 0));
  list.offer(grasp_at(0.04, 0.1), hand_at(0, 0));
  EXPECT_DOUBLE_EQ(list[0].solution.X_ObjectHand[3], 0.00);
  list.rerank(hand_at(0.045, 0.0));
  EXPECT_DOUBLE_EQ(list[0].solution.X_ObjectHand[3], 0.04);
}

TEST(SolutionList, BetterQualityOutweighsASmallDistance) {
  SolutionList list(4, SolutionRanking{});
  list.offer(grasp_at(0.000, 0.05), hand_at(0, 0));
  list.offer(grasp_at(0.010, 0.30), hand_at(0, 0));  // 0.2 farther, 0.5 better
  EXPECT_DOUBLE_EQ(list[0].solution.epsilon, 0.30);
}

TEST(SolutionList, DuplicateKeepsTheBetterEpsilon) {
  SolutionList list(4, SolutionRanking{});
  list.offer(grasp_at(0.000, 0.10), hand_at(0, 0));
  EXPECT_TRUE(list.offer(grasp_at(0.001, 0.20), hand_at(0, 0)));
  EXPECT_FALSE(list.offer(grasp_at(0.002, 0.15), hand_at(0, 0)));
  ASSERT_EQ(list.size(), 1u);
  EXPECT_DOUBLE_EQ(list[0].solution.epsilon, 0.20);
}

TEST(SolutionList, GivesKeptSolutionsUniqueIds) {
  SolutionList list(4, SolutionRanking{});
  list.offer(grasp_at(0.00, 0.1), hand_at(0, 0));
  list.offer(grasp_at(0.02, 0.1), hand_at(0, 0));
  EXPECT_NE(list[0].solution.solution_id, 0u);
  EXPECT_NE(list[0].solution.solution_id, list[1].solution.solution_id);
}

// With the hold check: nothing is shown before its check passed, checks
// are asked for best-ranked first, a dropped grasp leaves the list and a
// held one is not traded for an unchecked near-copy.
TEST(SolutionList, ShowsOnlyHeldGraspsAndDropsTheOnesThatFailed) {
  SolutionList list(4, SolutionRanking{});
  list.set_shown_only_held(true);
  ASSERT_TRUE(list.offer(grasp_at(0.0, 0.3), hand_at(0, 0)));
  ASSERT_TRUE(list.offer(grasp_at(0.1, 0.2), hand_at(0, 0)));
  planner::online::SolutionSnapshot snapshot{};
  list.fill(snapshot);
  EXPECT_EQ(snapshot.solution_count, 0u);
  EXPECT_EQ(list.best_shown(), SolutionList::kNone);

  ASSERT_EQ(list.next_unchecked(), 0u);
  list.mark_hold_pending(0);
  ASSERT_EQ(list.next_unchecked(), 1u);
  TestedGrasp best = list[0];
  best.hold_checked = true;
  best.held = false;
  EXPECT_TRUE(list.apply_hold_verdict(best));
  EXPECT_EQ(list.size(), 1u);
  EXPECT_DOUBLE_EQ(list[0].solution.epsilon, 0.2);

  TestedGrasp second = list[0];
  second.hold_checked = true;
  second.held = true;
  EXPECT_TRUE(list.apply_hold_verdict(second));
  list.fill(snapshot);
  ASSERT_EQ(snapshot.solution_count, 1u);
  EXPECT_DOUBLE_EQ(snapshot.solutions[0].epsilon, 0.2);
  EXPECT_EQ(list.best_shown(), 0u);
  EXPECT_EQ(list.next_unchecked(), SolutionList::kNone);
  // Below the grasp shown: not checked; above it: next.
  ASSERT_TRUE(list.offer(grasp_at(0.3, 0.1), hand_at(0, 0)));
  EXPECT_EQ(list.next_unchecked(), SolutionList::kNone);
  ASSERT_TRUE(list.offer(grasp_at(-0.2, 0.4), hand_at(0, 0)));
  list.rerank(hand_at(-0.2, 0));
  EXPECT_EQ(list.next_unchecked(), 0u);

  // An unchecked near-copy with a better epsilon does not replace it.
  EXPECT_FALSE(list.offer(grasp_at(0.1001, 0.25), hand_at(0, 0)));
  // A verdict on a solution no longer listed changes nothing.
  EXPECT_FALSE(list.apply_hold_verdict(best));
  EXPECT_EQ(list.size(), 3u);
}

}  // namespace
