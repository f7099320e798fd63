// Epsilon on sets whose answer is known in closed form (worked out below),
// for both the fast search and the Qhull reference.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "planner/quality/expanding_polytope.hpp"
#include "planner/quality/grasp_quality.hpp"
#include "planner/quality/qhull_quality.hpp"
#include "random_grasps.hpp"

namespace {

using namespace planner::quality;
using planner::Vector3;
using Point3 = Eigen::Matrix<double, 3, 1>;
using Point6 = Eigen::Matrix<double, 6, 1>;

template <int D>
void expect_epsilon(const std::vector<Eigen::Matrix<double, D, 1>>& points, double expected) {
  ExpandingPolytope<D> fast(points.size());
  QhullQuality qhull;
  const QualityResult fast_result = fast.epsilon(points);
  const QualityResult reference = qhull.epsilon_and_volume<D>(points);
  EXPECT_EQ(fast_result.status, QualityStatus::ok);
  EXPECT_NEAR(fast_result.epsilon, expected, 1e-12);
  EXPECT_NEAR(reference.epsilon, expected, 1e-12);
}

// Six frictionless fingers on the faces of a cube, force space only: the
// forces are +-e_x, +-e_y, +-e_z, an octahedron whose faces x+y+z = 1 lie at
// distance 1/sqrt(3) from the origin.
TEST(AnalyticEpsilon, CubeFaceFrictionlessForcesFormAnOctahedron) {
  std::vector<Contact> contacts;
  for (int axis = 0; axis < 3; ++axis) {
    for (const double side : {-1.0, 1.0}) {
      Contact contact;
      contact.type = ContactType::frictionless;
      contact.position_m = side * Vector3::Unit(axis);
      contact.normal = -side * Vector3::Unit(axis);
      contacts.push_back(contact);
    }
  }
  expect_epsilon<3>(quality_test::forces_of(contacts, 8), 1.0 / std::sqrt(3.0));
}

// Two antipodal point contacts at +-x on a sphere, force space: each cone
// gives a regular octagon of circumradius mu in the plane x = -+1. The hull is
// an octagonal prism: caps at distance 1, sides at the octagon's inradius
// mu cos(pi/8). epsilon = min(1, mu cos(pi/8)).
TEST(AnalyticEpsilon, AntipodalPointContactsFormAnOctagonalPrism) {
  for (const double mu : {0.2, 0.5, 1.0, 2.0}) {
    std::vector<Contact> contacts;
    for (const double side : {-1.0, 1.0}) {
      Contact contact;
      contact.position_m = side * Vector3::UnitX();
      contact.normal = -side * Vector3::UnitX();
      contact.tangent = Vector3::UnitY();
      contact.friction = mu;
      contacts.push_back(contact);
    }
    SCOPED_TRACE(mu);
    expect_epsilon<3>(quality_test::forces_of(contacts, 8),
                      std::min(1.0, mu * std::cos(std::numbers::pi / 8)));
  }
}

// The 6-D cross-polytope conv{+-e_i}: facets sum(s_i x_i) = 1, distance 1/sqrt(6).
TEST(AnalyticEpsilon, CrossPolytope6D) {
  std::vector<Point6> points;
  for (int i = 0; i < 6; ++i) {
    points.push_back(Point6::Unit(i));
    points.push_back(-Point6::Unit(i));
  }
  expect_epsilon<6>(points, 1.0 / std::sqrt(6.0));
}

// The 6-D cube [-s, s]^6 (64 vertices): facets x_i = +-s, distance s.
TEST(AnalyticEpsilon, Hypercube6D) {
  std::vector<Point6> points;
  for (int mask = 0; mask < 64; ++mask) {
    Point6 p;
    for (int i = 0; i < 6; ++i) {
      p[i] = (mask >> i) & 1 ? 0.3 : -0.3;
    }
    points.push_back(p);
  }
  expect_epsilon<6>(points, 0.3);
}

// A 6-D cube shifted so the origin is a vertex: not strictly inside -> 0.
TEST(AnalyticEpsilon, OriginAtAVertexGivesZero) {
  std::vector<Point6> points;
  for (int mask = 0; mask < 64; ++mask) {
    Point6 p;
    for (int i = 0; i < 6; ++i) {
      p[i] = (mask >> i) & 1 ? 1.0 : 0.0;
    }
    points.push_back(p);
  }
  expect_epsilon<6>(points, 0.0);
  ExpandingPolytope<6> fast(64);
  EXPECT_FALSE(is_closed(fast.epsilon(points)));
}

// Scaling every wrench by k scales epsilon by k (the metric is a distance).
TEST(AnalyticEpsilon, ScalesLinearly) {
  std::mt19937 random(11);
  const auto wrenches =
      quality_test::wrenches_of(quality_test::random_grasp(random, 4, 0.8), WrenchFrame{}, 8);
  ExpandingPolytope<6> fast(wrenches.size());
  const double base = fast.epsilon(wrenches).epsilon;
  ASSERT_GT(base, 0.0);
  for (const double k : {1e-3, 7.0, 1e3}) {
    std::vector<Wrench> scaled = wrenches;
    for (Wrench& w : scaled) {
      w *= k;
    }
    EXPECT_NEAR(fast.epsilon(scaled).epsilon, k * base, 1e-12 * k);
  }
}

// Frictionless contacts at the six face centres of a cube push through the
// centre: zero torque, so the GWS lies in the 3-D force subspace of R^6 and
// cannot contain a 6-D ball: not closed, epsilon 0.
TEST(AnalyticEpsilon, FaceCentreFrictionlessContactsAreNotFormClosure) {
  std::vector<Contact> contacts;
  for (int axis = 0; axis < 3; ++axis) {
    for (const double side : {-1.0, 1.0}) {
      Contact contact;
      contact.type = ContactType::frictionless;
      contact.position_m = side * Vector3::Unit(axis);
      contact.normal = -side * Vector3::Unit(axis);
      contacts.push_back(contact);
    }
  }
  GraspEvaluator evaluator(6);
  const QualityResult result = evaluator.evaluate(contacts, WrenchFrame{}, true);
  EXPECT_EQ(result.status, QualityStatus::not_full_dimensional);
  EXPECT_EQ(result.epsilon, 0.0);
  EXPECT_EQ(result.volume, 0.0);
  EXPECT_FALSE(evaluator.form_closure(contacts, WrenchFrame{}));
}

// Two antipodal point contacts cannot resist torque about the line joining
// them (every wrench has zero torque about x): flat GWS, epsilon 0.
TEST(AnalyticEpsilon, TwoAntipodalPointContactsAreNotForceClosure) {
  std::vector<Contact> contacts;
  for (const double side : {-1.0, 1.0}) {
    Contact contact;
    contact.position_m = side * Vector3::UnitX();
    contact.normal = -side * Vector3::UnitX();
    contact.friction = 1.0;
    contacts.push_back(contact);
  }
  GraspEvaluator evaluator(2);
  const QualityResult result = evaluator.evaluate(contacts, WrenchFrame{}, false);
  EXPECT_EQ(result.epsilon, 0.0);
  EXPECT_FALSE(is_closed(result));
}

// Twelve frictionless contacts, two per cube face, offset by a along one
// in-face axis chosen cyclically. Their wrenches are (-e_x, +-a tz),
// (+e_x, +-a ty), (-e_y, +-a tx), (+e_y, +-a tz), (-e_z, +-a ty),
// (+e_z, +-a tx) (force, torque; r = 1). If some u had u.w <= 0 for all of
// them, the x pairs would force a|u_tz| <= u_fx <= -a|u_ty|, i.e.
// u_fx = u_ty = u_tz = 0, and likewise y and z give u_fy = u_tx = 0 and
// u_fz = 0: the wrenches positively span R^6, so this is form closure.
// With a = 0 (face centres) the torques vanish and it is not.
TEST(AnalyticEpsilon, TwelveOffsetFaceContactsAreFormClosure) {
  auto contact_at = [](Vector3 position, Vector3 normal) {
    Contact contact;
    contact.type = ContactType::point;
    contact.friction = 0.5;  // form closure ignores it
    contact.position_m = position;
    contact.normal = normal;
    return contact;
  };
  const double a = 0.5;
  std::vector<Contact> contacts;
  for (const double s : {-a, a}) {
    contacts.push_back(contact_at({1, s, 0}, {-1, 0, 0}));
    contacts.push_back(contact_at({-1, 0, s}, {1, 0, 0}));
    contacts.push_back(contact_at({0, 1, s}, {0, -1, 0}));
    contacts.push_back(contact_at({s, -1, 0}, {0, 1, 0}));
    contacts.push_back(contact_at({s, 0, 1}, {0, 0, -1}));
    contacts.push_back(contact_at({0, s, -1}, {0, 0, 1}));
  }
  GraspEvaluator evaluator(12);
  EXPECT_TRUE(evaluator.form_closure(contacts, WrenchFrame{}));
  // The frictionless wrenches agree with the Qhull reference.
  std::vector<Contact> frictionless = contacts;
  for (Contact& contact : frictionless) {
    contact.type = ContactType::frictionless;
  }
  const QualityResult fast_result = evaluator.evaluate(frictionless, WrenchFrame{}, true);
  QhullQuality qhull;
  const QualityResult reference =
      qhull.epsilon_and_volume<6>(quality_test::wrenches_of(frictionless, WrenchFrame{}, 8));
  EXPECT_TRUE(is_closed(reference));
  EXPECT_NEAR(fast_result.epsilon, reference.epsilon, 1e-12);
  EXPECT_NEAR(fast_result.volume, reference.volume, 1e-12);
  for (Contact& contact : contacts) {
    contact.position_m = contact.position_m.cwiseSign().cwiseProduct(
        (contact.position_m.array().abs() > 0.9).cast<double>().matrix());
  }
  EXPECT_FALSE(evaluator.form_closure(contacts, WrenchFrame{}));
}

}  // namespace
