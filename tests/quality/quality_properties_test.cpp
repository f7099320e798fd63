// Properties the metric must have: more contacts never hurt (L1), and the
// answer does not depend on how the whole grasp is placed in space.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <random>

#include "planner/quality/grasp_quality.hpp"
#include "random_grasps.hpp"

namespace {

using namespace planner::quality;
using planner::Vector3;

TEST(QualityProperties, AddingAContactNeverLowersL1Epsilon) {
  // The new GWS hull contains the old one, so its inscribed ball is no smaller.
  std::mt19937 random(42);
  GraspEvaluator evaluator(10);
  const WrenchFrame frame{Vector3(0.01, 0.02, -0.03), 0.9};
  int increased = 0;
  for (int i = 0; i < 300; ++i) {
    std::vector<Contact> contacts = quality_test::random_grasp(random, 3 + i % 4, 0.6);
    double previous = evaluator.evaluate(contacts, frame, false).epsilon;
    while (contacts.size() < 10) {
      contacts.push_back(quality_test::random_sphere_contact(random, 1.0, 0.6));
      const QualityResult result = evaluator.evaluate(contacts, frame, false);
      ASSERT_EQ(result.status, QualityStatus::ok);
      EXPECT_GE(result.epsilon, previous - 1e-12);
      increased += result.epsilon > previous + 1e-6 ? 1 : 0;
      previous = result.epsilon;
    }
  }
  EXPECT_GT(increased, 100);  // the property is exercised, not vacuous
}

TEST(QualityProperties, RigidMotionOfGraspAndObjectLeavesEpsilonUnchanged) {
  // Rotating positions, normals, tangents and the centre by R (and shifting
  // all by t) maps each wrench (f, tau) to (R f, R tau): an orthogonal map of
  // R^6 that fixes the origin, so distances to the hull facets are kept.
  std::mt19937 random(9);
  std::uniform_real_distribution<double> angle(-3.14, 3.14);
  GraspEvaluator evaluator(8);
  int closed = 0;
  for (int i = 0; i < 200; ++i) {
    std::vector<Contact> contacts = quality_test::random_grasp(random, 3 + i % 5, 0.5);
    for (Contact& contact : contacts) {
      contact.tangent = (contact.normal.cross(quality_test::random_unit(random))).normalized();
    }
    const WrenchFrame frame{Vector3(0.02, 0.0, 0.05), 0.7};
    const QualityResult before = evaluator.evaluate(contacts, frame, true);
    const Eigen::Matrix3d rotation =
        Eigen::AngleAxisd(angle(random), quality_test::random_unit(random)).toRotationMatrix();
    const Vector3 shift(0.3, -1.2, 2.0);
    for (Contact& contact : contacts) {
      contact.position_m = rotation * contact.position_m + shift;
      contact.normal = rotation * contact.normal;
      contact.tangent = rotation * *contact.tangent;
    }
    const WrenchFrame moved{rotation * frame.center_m + shift, frame.torque_scale_m};
    const QualityResult after = evaluator.evaluate(contacts, moved, true);
    EXPECT_NEAR(after.epsilon, before.epsilon, 1e-12);
    EXPECT_NEAR(after.volume, before.volume, 1e-10 * std::max(1.0, before.volume));
    closed += is_closed(before) ? 1 : 0;
  }
  EXPECT_GT(closed, 20);
}

}  // namespace
