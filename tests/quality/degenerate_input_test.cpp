// Degenerate and invalid input: a defined answer (not closed, epsilon 0),
// never a crash or an endless loop.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

#include "planner/quality/expanding_polytope.hpp"
#include "planner/quality/grasp_quality.hpp"
#include "planner/quality/qhull_quality.hpp"
#include "random_grasps.hpp"

namespace {

using namespace planner::quality;
using planner::Vector3;
using Point6 = Eigen::Matrix<double, 6, 1>;

TEST(DegenerateInput, FewerThanSevenPointsIsFlat) {
  ExpandingPolytope<6> fast(16);
  std::vector<Point6> points;
  for (int i = 0; i < 6; ++i) {
    points.push_back(Point6::Unit(i) - Point6::Constant(0.1));
    const QualityResult result = fast.epsilon(points);
    EXPECT_EQ(result.status, QualityStatus::not_full_dimensional);
    EXPECT_EQ(result.epsilon, 0.0);
  }
}

TEST(DegenerateInput, ManyPointsInAHyperplaneAreFlat) {
  // 40 points with x_5 = 0 exactly: only 6 affinely independent.
  std::mt19937 random(1);
  std::normal_distribution<double> gauss(0.0, 1.0);
  std::vector<Point6> points(40);
  for (Point6& p : points) {
    for (int k = 0; k < 5; ++k) {
      p[k] = gauss(random);
    }
    p[5] = 0.0;
  }
  ExpandingPolytope<6> fast(40);
  const QualityResult result = fast.epsilon_and_volume(points);
  EXPECT_EQ(result.status, QualityStatus::not_full_dimensional);
  EXPECT_EQ(result.epsilon, 0.0);
  EXPECT_EQ(result.volume, 0.0);
  QhullQuality qhull;
  EXPECT_EQ(qhull.epsilon_and_volume<6>(points).epsilon, 0.0);
}

TEST(DegenerateInput, AllPointsEqualOrZero) {
  ExpandingPolytope<6> fast(20);
  std::vector<Point6> same(20, Point6::Constant(0.3));
  EXPECT_EQ(fast.epsilon(same).status, QualityStatus::not_full_dimensional);
  std::vector<Point6> zero(20, Point6::Zero());
  EXPECT_EQ(fast.epsilon(zero).status, QualityStatus::not_full_dimensional);
  EXPECT_EQ(fast.epsilon(zero).epsilon, 0.0);
}

TEST(DegenerateInput, NonFiniteWrenchesAreInvalid) {
  ExpandingPolytope<6> fast(20);
  std::vector<Point6> points(20, Point6::Identity(6, 1));
  for (std::size_t i = 0; i < points.size(); ++i) {
    points[i] = Point6::Unit(static_cast<int>(i % 6)) * (i % 2 == 0 ? 1.0 : -1.0);
  }
  points[7][2] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(fast.epsilon(points).status, QualityStatus::invalid_input);
  points[7][2] = std::numeric_limits<double>::infinity();
  EXPECT_EQ(fast.epsilon(points).epsilon, 0.0);
}

TEST(DegenerateInput, ZeroOrNanNormalMakesTheGraspInvalid) {
  std::mt19937 random(3);
  std::vector<Contact> contacts = quality_test::random_grasp(random, 5, 1.0);
  GraspEvaluator evaluator(5);
  ASSERT_TRUE(is_closed(evaluator.evaluate(contacts, WrenchFrame{}, false)));
  contacts[2].normal = Vector3::Zero();
  QualityResult result = evaluator.evaluate(contacts, WrenchFrame{}, true);
  EXPECT_EQ(result.status, QualityStatus::invalid_input);
  EXPECT_EQ(result.epsilon, 0.0);
  contacts[2].normal = Vector3(std::nan(""), 0.0, 1.0);
  result = evaluator.evaluate(contacts, WrenchFrame{}, true);
  EXPECT_EQ(result.status, QualityStatus::invalid_input);
  EXPECT_FALSE(evaluator.form_closure(contacts, WrenchFrame{}));
}

TEST(DegenerateInput, ZeroFrictionFewContactsIsNotClosed) {
  // mu = 0 collapses each cone to its normal (8 equal wrenches); 4 contacts
  // give at most 4 distinct wrenches: flat in 6-D.
  std::mt19937 random(4);
  GraspEvaluator evaluator(4);
  const QualityResult result =
      evaluator.evaluate(quality_test::random_grasp(random, 4, 0.0), WrenchFrame{}, true);
  EXPECT_EQ(result.status, QualityStatus::not_full_dimensional);
  EXPECT_EQ(result.epsilon, 0.0);
}

TEST(DegenerateInput, CoplanarContactsWithInPlaneNormalsAreFlat) {
  // Contacts in z = 0 pushing within that plane, frictionless: every force
  // has f_z = 0 and every torque is along z: the GWS is 3-D.
  std::vector<Contact> contacts;
  for (int i = 0; i < 10; ++i) {
    Contact contact;
    contact.type = ContactType::frictionless;
    const double angle = 0.6 * i;
    contact.position_m = Vector3(std::cos(angle), std::sin(angle), 0.0);
    contact.normal = Vector3(-std::cos(angle + 0.3), -std::sin(angle + 0.3), 0.0);
    contacts.push_back(contact);
  }
  GraspEvaluator evaluator(10);
  const QualityResult result = evaluator.evaluate(contacts, WrenchFrame{}, true);
  EXPECT_EQ(result.epsilon, 0.0);
  EXPECT_FALSE(is_closed(result));
}

TEST(DegenerateInput, TooManyPointsReportsCapacity) {
  ExpandingPolytope<6> fast(8);
  std::vector<Point6> points(9, Point6::Zero());
  EXPECT_EQ(fast.epsilon(points).status, QualityStatus::capacity_exceeded);
  GraspEvaluator evaluator(2);
  std::mt19937 random(5);
  EXPECT_EQ(
      evaluator.evaluate(quality_test::random_grasp(random, 3, 0.5), WrenchFrame{}, false).status,
      QualityStatus::capacity_exceeded);
}

TEST(DegenerateInput, SmallFacetBudgetReportsCapacityNotAWrongAnswer) {
  std::mt19937 random(6);
  const auto wrenches =
      quality_test::wrenches_of(quality_test::random_grasp(random, 6, 0.8), WrenchFrame{}, 8);
  ExpandingPolytope<6> tiny(wrenches.size(), 10);
  const QualityResult result = tiny.epsilon_and_volume(wrenches);
  EXPECT_EQ(result.status, QualityStatus::capacity_exceeded);
  EXPECT_EQ(result.epsilon, 0.0);
}

TEST(UpperBoundTheorem, FacetCounts) {
  EXPECT_EQ(max_facets_of_polytope(4, 3), 4u);      // tetrahedron
  EXPECT_EQ(max_facets_of_polytope(10, 3), 16u);    // 2n - 4
  EXPECT_EQ(max_facets_of_polytope(7, 6), 7u);      // 6-simplex
  EXPECT_EQ(max_facets_of_polytope(32, 6), 4032u);  // n(n-4)(n-5)/6
  EXPECT_EQ(max_facets_of_polytope(80, 6), 76000u);
}

}  // namespace
