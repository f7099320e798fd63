// QhullQuality::epsilon (Qhull's fastest exact options, no volume) gives the
// epsilon of QhullQuality::epsilon_and_volume: the bench's "Qhull at its
// fastest" figure times the same answer.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "planner/quality/qhull_quality.hpp"
#include "random_grasps.hpp"

namespace {

using namespace planner::quality;
using planner::Vector3;

TEST(QhullEpsilonOnly, SameEpsilonAsEpsilonAndVolumeOnRandomGrasps) {
  std::mt19937 random(1919);
  std::uniform_int_distribution<int> contacts(3, 7);
  std::uniform_int_distribution<int> edges(3, 8);
  std::uniform_real_distribution<double> friction(0.05, 1.2);
  QhullQuality qhull;
  int closed = 0;
  for (int i = 0; i < 300; ++i) {
    const auto grasp = quality_test::random_grasp(random, contacts(random), friction(random));
    const auto wrenches = quality_test::wrenches_of(
        grasp, WrenchFrame{Vector3(0.05, -0.02, 0.01), 0.8}, edges(random));
    const QualityResult reference = qhull.epsilon_and_volume<6>(wrenches);
    const QualityResult fastest = qhull.epsilon<6>(wrenches);
    ASSERT_EQ(fastest.status, reference.status) << "grasp " << i;
    // Same facet planes: rounding-level agreement at most.
    EXPECT_NEAR(fastest.epsilon, reference.epsilon, 1e-14 * std::max(1.0, reference.epsilon))
        << "grasp " << i;
    closed += is_closed(reference) ? 1 : 0;
  }
  EXPECT_GT(closed, 30);  // both answers are exercised
  EXPECT_LT(closed, 300);
}

TEST(QhullEpsilonOnly, SameEpsilonInForceSpace) {
  std::mt19937 random(19);
  QhullQuality qhull;
  for (int i = 0; i < 300; ++i) {
    std::vector<Contact> grasp;
    for (int c = 0; c < 6; ++c) {
      grasp.push_back(quality_test::random_sphere_contact(random, 1.0, 0.5, 1.2));
    }
    const auto forces = quality_test::forces_of(grasp, 8);
    EXPECT_NEAR(qhull.epsilon<3>(forces).epsilon, qhull.epsilon_and_volume<3>(forces).epsilon,
                1e-14)
        << "set " << i;
  }
}

TEST(QhullEpsilonOnly, LeavesTheVolumeUncomputed) {
  std::mt19937 random(3);
  const auto grasp = quality_test::random_grasp(random, 4, 0.5);
  QhullQuality qhull;
  const QualityResult result =
      qhull.epsilon<6>(quality_test::wrenches_of(grasp, WrenchFrame{Vector3::Zero(), 1.0}, 8));
  EXPECT_EQ(result.status, QualityStatus::ok);
  EXPECT_TRUE(std::isnan(result.volume));
}

TEST(QhullEpsilonOnly, FlatInputIsNotFullDimensional) {
  std::vector<Eigen::Matrix<double, 3, 1>> flat;
  for (int i = 0; i < 8; ++i) {
    flat.emplace_back(std::cos(i), std::sin(i), 0.0);
  }
  QhullQuality qhull;
  EXPECT_EQ(qhull.epsilon<3>(flat).status, QualityStatus::not_full_dimensional);
}

}  // namespace
