// The fast expanding-polytope epsilon agrees with the Qhull reference on
// thousands of random and adversarial wrench sets.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "planner/quality/expanding_polytope.hpp"
#include "planner/quality/qhull_quality.hpp"
#include "random_grasps.hpp"

namespace {

using namespace planner::quality;
using planner::Vector3;
using Point3 = Eigen::Matrix<double, 3, 1>;
using Point6 = Eigen::Matrix<double, 6, 1>;

constexpr double kAgreement = 1e-9;  // absolute, torque-scaled units

struct Tally {
  int cases = 0;
  int closed = 0;
  double worst = 0.0;
};

// Compares epsilon (and, when asked, volume) and returns false on mismatch.
template <int D>
bool agree(ExpandingPolytope<D>& fast, QhullQuality& qhull,
           const std::vector<Eigen::Matrix<double, D, 1>>& points, Tally& tally, bool volume,
           double tolerance = kAgreement) {
  const QualityResult reference = qhull.epsilon_and_volume<D>(points);
  const QualityResult result = volume ? fast.epsilon_and_volume(points) : fast.epsilon(points);
  const double gap = std::abs(result.epsilon - reference.epsilon);
  ++tally.cases;
  tally.closed += is_closed(reference) ? 1 : 0;
  tally.worst = std::max(tally.worst, gap);
  bool ok = gap <= tolerance && (result.status == QualityStatus::ok ||
                                 result.status == QualityStatus::not_full_dimensional);
  if (volume && reference.status == QualityStatus::ok && result.status == QualityStatus::ok) {
    ok = ok && std::abs(result.volume - reference.volume) <=
                   1e-9 * std::max(1.0, std::abs(reference.volume));
  }
  EXPECT_TRUE(ok) << "fast " << result.epsilon << " (" << to_string(result.status) << ", vol "
                  << result.volume << ") vs qhull " << reference.epsilon << " ("
                  << to_string(reference.status) << ", vol " << reference.volume << ")";
  return ok;
}

TEST(FastVsQhull, RandomGrasps6D) {
  std::mt19937 random(2026);
  std::uniform_int_distribution<int> contacts(3, 7);
  std::uniform_int_distribution<int> edges(3, 8);
  std::uniform_real_distribution<double> friction(0.05, 1.2);
  ExpandingPolytope<6> fast(64);
  QhullQuality qhull;
  Tally tally;
  for (int i = 0; i < 700; ++i) {
    const int count = contacts(random);
    const int edge_count = edges(random);
    if (count * edge_count > 64) {
      continue;
    }
    const auto grasp = quality_test::random_grasp(random, count, friction(random));
    const WrenchFrame frame{Vector3(0.05, -0.02, 0.01), 0.8};
    if (!agree<6>(fast, qhull, quality_test::wrenches_of(grasp, frame, edge_count), tally,
                  i % 3 == 0)) {
      break;
    }
  }
  std::printf("6-D random: %d cases, %d closed, worst gap %.3g\n", tally.cases, tally.closed,
              tally.worst);
  EXPECT_GT(tally.closed, tally.cases / 10);  // the sample exercises both answers
  EXPECT_LT(tally.closed, tally.cases);
}

TEST(FastVsQhull, RandomForceSpaces3D) {
  // The stage-1 case: up to 19 contacts x 8 edges in force space.
  std::mt19937 random(19);
  std::uniform_int_distribution<int> contacts(3, 19);
  std::uniform_real_distribution<double> friction(0.0, 1.0);
  ExpandingPolytope<3> fast(19 * 8);
  QhullQuality qhull;
  Tally tally;
  for (int i = 0; i < 2000; ++i) {
    std::vector<Contact> grasp;
    const int count = contacts(random);
    for (int c = 0; c < count; ++c) {
      grasp.push_back(quality_test::random_sphere_contact(random, 1.0, friction(random), 1.2));
    }
    auto forces = quality_test::forces_of(grasp, 8);
    // The potential-quality energy scales each contact's forces by a factor
    // in [0, 2]; mimic it.
    std::uniform_real_distribution<double> factor(0.3, 2.0);
    for (std::size_t c = 0; c < forces.size(); c += 8) {
      const double f = factor(random);
      for (std::size_t k = c; k < c + 8; ++k) {
        forces[k] *= f;
      }
    }
    if (!agree<3>(fast, qhull, forces, tally, i % 2 == 0)) {
      break;
    }
  }
  std::printf("3-D random: %d cases, %d closed, worst gap %.3g\n", tally.cases, tally.closed,
              tally.worst);
  EXPECT_GT(tally.closed, 0);
}

TEST(FastVsQhull, RandomPointClouds) {
  // Unstructured clouds (general position) around a random centre, so the
  // origin is inside, outside or near the boundary.
  std::mt19937 random(7);
  std::normal_distribution<double> gauss(0.0, 1.0);
  std::uniform_int_distribution<int> sizes(7, 60);
  ExpandingPolytope<6> fast(60);
  QhullQuality qhull;
  Tally tally;
  for (int i = 0; i < 400; ++i) {
    std::vector<Point6> points(static_cast<std::size_t>(sizes(random)));
    Point6 centre;
    for (int k = 0; k < 6; ++k) {
      centre[k] = 0.5 * gauss(random);
    }
    for (Point6& p : points) {
      for (int k = 0; k < 6; ++k) {
        p[k] = gauss(random) + centre[k];
      }
    }
    if (!agree<6>(fast, qhull, points, tally, i % 2 == 0)) {
      break;
    }
  }
  std::printf("clouds: %d cases, %d closed, worst gap %.3g\n", tally.cases, tally.closed,
              tally.worst);
}

TEST(FastVsQhull, HugeAndTinyScales) {
  std::mt19937 random(99);
  ExpandingPolytope<6> fast(48);
  QhullQuality qhull;
  Tally tally;
  for (const double scale : {1e-6, 1e-3, 1e2, 1e3}) {
    for (int i = 0; i < 25; ++i) {
      const auto grasp = quality_test::random_grasp(random, 4 + i % 3, 0.7);
      auto wrenches = quality_test::wrenches_of(grasp, WrenchFrame{}, 8);
      for (Wrench& w : wrenches) {
        w *= scale;
      }
      // Qhull's own rounding grows with the coordinates (about 1e-15 x scale
      // per operation), so beyond scale 1 agreement is asked relative to it.
      if (!agree<6>(fast, qhull, wrenches, tally, true, kAgreement * std::max(1.0, scale))) {
        return;
      }
    }
  }
  std::printf("scales: %d cases, %d closed, worst gap %.3g\n", tally.cases, tally.closed,
              tally.worst);
}

TEST(FastVsQhull, TorqueScaleFarFromTheGraspSize) {
  // Huge torques (torque_scale 100x smaller than the grasp) and negligible
  // ones (100x larger).
  std::mt19937 random(5);
  ExpandingPolytope<6> fast(48);
  QhullQuality qhull;
  Tally tally;
  for (const double torque_scale_m : {0.01, 100.0}) {
    for (int i = 0; i < 40; ++i) {
      const auto grasp = quality_test::random_grasp(random, 4 + i % 3, 0.6);
      const auto wrenches =
          quality_test::wrenches_of(grasp, WrenchFrame{Vector3::Zero(), torque_scale_m}, 8);
      if (!agree<6>(fast, qhull, wrenches, tally, true)) {
        return;
      }
    }
  }
}

TEST(FastVsQhull, OriginOnTheBoundary) {
  // Shift each set so one Qhull facet plane passes through the origin, then
  // a hair inside and outside: epsilon 0 or tiny, the same on both paths.
  std::mt19937 random(3);
  std::normal_distribution<double> gauss(0.0, 1.0);
  ExpandingPolytope<6> fast(40);
  QhullQuality qhull;
  Tally tally;
  for (int i = 0; i < 60; ++i) {
    std::vector<Point6> points(40);
    for (Point6& p : points) {
      for (int k = 0; k < 6; ++k) {
        p[k] = gauss(random);
      }
    }
    // The fast solver's nearest facet is a hull facet at distance epsilon
    // along some unit normal u; find u from the face touching the ball by
    // shrinking: shift by epsilon * u for a random support direction instead.
    ExpandingPolytope<6> probe(40);
    const double eps = probe.epsilon(points).epsilon;
    ASSERT_GT(eps, 0.0);
    // The point of the boundary nearest the origin is at distance eps; moving
    // the set by (eps + delta) along -u where u is that direction puts the
    // origin on, inside or outside the boundary. Find u by least support.
    Point6 best_u = Point6::Unit(0);
    double best_h = 1e300;
    for (int trial = 0; trial < 2000; ++trial) {
      Point6 u;
      for (int k = 0; k < 6; ++k) {
        u[k] = gauss(random);
      }
      u.normalize();
      double h = -1e300;
      for (const Point6& p : points) {
        h = std::max(h, p.dot(u));
      }
      if (h < best_h) {
        best_h = h;
        best_u = u;
      }
    }
    for (const double delta : {0.0, 1e-12, -1e-12, 1e-10}) {
      std::vector<Point6> shifted = points;
      for (Point6& p : shifted) {
        p -= (best_h + delta) * best_u;
      }
      if (!agree<6>(fast, qhull, shifted, tally, false)) {
        return;
      }
    }
  }
}

TEST(FastVsQhull, NearDegenerateSets) {
  std::mt19937 random(8);
  std::normal_distribution<double> gauss(0.0, 1.0);
  ExpandingPolytope<6> fast(64);
  QhullQuality qhull;
  Tally tally;
  for (int i = 0; i < 300; ++i) {
    std::vector<Point6> points(static_cast<std::size_t>(10 + i % 40));
    const double thickness = std::pow(10.0, -static_cast<double>(3 + i % 12));
    for (Point6& p : points) {
      for (int k = 0; k < 5; ++k) {
        p[k] = gauss(random);
      }
      p[5] = thickness * gauss(random);  // almost flat in the last axis
    }
    if (!agree<6>(fast, qhull, points, tally, false)) {
      return;
    }
  }
  // Coplanar contacts with zero friction (forces in the contact plane only)
  // and exact duplicates.
  for (int i = 0; i < 100; ++i) {
    std::vector<Contact> grasp;
    for (int c = 0; c < 6; ++c) {
      Contact contact;
      const double angle = std::uniform_real_distribution<double>(0.0, 6.283)(random);
      contact.position_m = Vector3(std::cos(angle), std::sin(angle), 0.0);
      contact.normal = -contact.position_m;
      contact.friction = i % 2 == 0 ? 0.0 : 0.5;
      grasp.push_back(contact);
    }
    if (!agree<6>(fast, qhull, quality_test::wrenches_of(grasp, WrenchFrame{}, 8), tally, true)) {
      return;
    }
  }
}

}  // namespace
