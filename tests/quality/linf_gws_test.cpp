// The L-infinity GWS: the fast search on the implicit Minkowski sum agrees
// with Qhull on the enumerated sum, and oversized sums are refused clearly.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <random>

#include "planner/quality/expanding_polytope.hpp"
#include "planner/quality/grasp_quality.hpp"
#include "planner/quality/minkowski.hpp"
#include "planner/quality/qhull_quality.hpp"
#include "random_grasps.hpp"

namespace {

using namespace planner::quality;

TEST(LinfGws, FastMinkowskiSearchAgreesWithQhullOnTheEnumeratedSum) {
  std::mt19937 random(31);
  ExpandingPolytope<6> fast(256, 200000);
  QhullQuality qhull;
  int closed = 0;
  for (int i = 0; i < 30; ++i) {
    const int contacts = 2 + i % 2;
    const auto grasp = quality_test::random_grasp(random, contacts, 0.7);
    const auto wrenches = quality_test::wrenches_of(grasp, WrenchFrame{}, 4);
    const std::vector<std::size_t> counts(static_cast<std::size_t>(contacts), 4);
    std::vector<Wrench> sum;
    ASSERT_FALSE(minkowski_points(wrenches, counts, sum).has_value());
    ASSERT_EQ(sum.size(), contacts == 2 ? 25u : 125u);
    const QualityResult reference = qhull.epsilon_and_volume<6>(sum);
    const QualityResult result = fast.epsilon_minkowski(wrenches, counts);
    EXPECT_NEAR(result.epsilon, reference.epsilon, 1e-9);
    closed += is_closed(reference) ? 1 : 0;
  }
  EXPECT_GT(closed, 3);
}

TEST(LinfGws, ContainsTheL1Gws) {
  // Every L1 point is a sum with one nonzero term, so eps_inf >= eps_1.
  std::mt19937 random(32);
  GraspEvaluator evaluator(4, 8, 8, 0, 128);
  int max_iterations = 0;
  for (int i = 0; i < 30; ++i) {
    const auto grasp = quality_test::random_grasp(random, 4, 0.6);
    const double l1 = evaluator.evaluate(grasp, WrenchFrame{}, false).epsilon;
    const QualityResult linf = evaluator.evaluate_linf(grasp, WrenchFrame{});
    ASSERT_EQ(linf.status, QualityStatus::ok);
    EXPECT_GE(linf.epsilon, l1 - 1e-12);
    max_iterations = std::max(max_iterations, linf.iterations);
  }
  std::printf("L-infinity search, 4 contacts x 8 edges: at most %d vertices added\n",
              max_iterations);
}

TEST(LinfGws, OversizedSumIsRefusedWithItsSize) {
  const std::vector<Wrench> wrenches(80, Wrench::Ones());
  const std::vector<std::size_t> counts(10, 8);  // 9^10 points
  std::vector<Wrench> sum;
  const auto error = minkowski_points(wrenches, counts, sum);
  ASSERT_TRUE(error.has_value());
  EXPECT_THAT(*error, ::testing::HasSubstr("more than 200000 points"));
  EXPECT_TRUE(sum.empty());
  EXPECT_FALSE(minkowski_point_count(counts).has_value());
}

}  // namespace
