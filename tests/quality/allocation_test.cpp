// The fast paths allocate nothing per call after construction (DESIGN.md §5).
#include <gtest/gtest.h>

#include <random>

#include "planner/quality/expanding_polytope.hpp"
#include "planner/quality/grasp_quality.hpp"
#include "random_grasps.hpp"
#include "test_support/allocation_counter.hpp"

namespace {

using namespace planner::quality;

TEST(QualityAllocation, FastEpsilonVolumeAndClosureAllocateNothing) {
  std::mt19937 random(77);
  std::vector<std::vector<Contact>> grasps;
  for (int i = 0; i < 50; ++i) {
    grasps.push_back(quality_test::random_grasp(random, 3 + i % 8, 0.1 + 0.02 * i));
  }
  GraspEvaluator evaluator(10, 8, 8, 0, 128);
  const WrenchFrame frame{planner::Vector3(0.0, 0.01, 0.0), 0.08};
  int closed = 0;
  test_support::AllocationScope scope;
  for (const auto& contacts : grasps) {
    closed += is_closed(evaluator.evaluate(contacts, frame, false)) ? 1 : 0;
    closed += is_closed(evaluator.evaluate(contacts, frame, true)) ? 1 : 0;
    closed += is_closed(evaluator.evaluate_linf(contacts, frame)) ? 1 : 0;
    closed += evaluator.form_closure(contacts, frame) ? 1 : 0;
  }
  EXPECT_EQ(scope.allocations(), 0u);
  EXPECT_GT(closed, 0);
}

TEST(QualityAllocation, ForceSpaceEpsilonAllocatesNothing) {
  std::mt19937 random(78);
  std::vector<std::vector<Force>> sets;
  for (int i = 0; i < 50; ++i) {
    sets.push_back(quality_test::forces_of(quality_test::random_grasp(random, 19, 0.5), 8));
  }
  ExpandingPolytope<3> fast(19 * 8);
  double total = 0.0;
  test_support::AllocationScope scope;
  for (const auto& forces : sets) {
    total += fast.epsilon(forces).epsilon;
    total += fast.epsilon_and_volume(forces).volume;
  }
  EXPECT_EQ(scope.allocations(), 0u);
  EXPECT_GT(total, 0.0);
}

}  // namespace
