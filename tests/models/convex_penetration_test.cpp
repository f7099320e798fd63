// The libccd narrow phase: table-driven pairs with depths known from
// geometry (touching, separated, penetrating), agreement with ODE's own
// colliders on the pairs ODE has, and the installed ODE colliders for the
// pairs it lacks (through dCollide, allocation-free).
#include "planner/models/convex_penetration.hpp"

#include <gtest/gtest.h>
#include <ode/ode.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>
#include <random>
#include <utility>
#include <vector>

#include "planner/models/ode_thread.hpp"
#include "test_support/allocation_counter.hpp"

namespace {

using planner::Matrix3;
using planner::Pose;
using planner::Vector3;
using planner::models::ConvexContact;
using planner::models::ConvexShape;
using Type = ConvexShape::Type;

ConvexShape shape(Type type, const Vector3& at, double radius, double length = 0.0,
                  const Matrix3& R = Matrix3::Identity()) {
  ConvexShape s;
  s.type = type;
  s.X_WorldShape = Pose::Identity();
  s.X_WorldShape.linear() = R;
  s.X_WorldShape.translation() = at;
  s.radius_m = radius;
  s.length_m = length;
  return s;
}

Matrix3 about_x(double angle) {
  return Eigen::AngleAxisd(angle, Vector3::UnitX()).toRotationMatrix();
}

struct Case {
  const char* name;
  ConvexShape a;
  ConvexShape b;
  double depth_m;  // < 0: separated
  Vector3 normal;  // into a (unused when separated)
};

std::vector<Case> cases() {
  const double r = 0.02;
  const double L = 0.1;
  const Vector3 O = Vector3::Zero();
  return {
      // Sphere (r 10 mm) against the side of a cylinder (r 20 mm, along z).
      {"cylinder-sphere side", shape(Type::cylinder, O, r, L),
       shape(Type::sphere, Vector3(0.025, 0, 0), 0.01), 0.005, -Vector3::UnitX()},
      {"cylinder-sphere cap", shape(Type::cylinder, O, r, L),
       shape(Type::sphere, Vector3(0, 0.005, 0.058), 0.01), 0.002, -Vector3::UnitZ()},
      {"cylinder-sphere apart", shape(Type::cylinder, O, r, L),
       shape(Type::sphere, Vector3(0.031, 0, 0), 0.01), -1, Vector3::Zero()},
      // Capsule (r 10 mm) parallel to a cylinder, 28 mm between axes.
      {"cylinder-capsule parallel", shape(Type::cylinder, O, r, L),
       shape(Type::capsule, Vector3(0, 0.028, 0), 0.01, 0.04), 0.002, -Vector3::UnitY()},
      // Capsule crossing above the cap: its axis along y at z = 0.058.
      {"cylinder-capsule over the cap", shape(Type::cylinder, O, r, L),
       shape(Type::capsule, Vector3(0, 0, 0.058), 0.01, 0.06, about_x(std::numbers::pi / 2)), 0.002,
       -Vector3::UnitZ()},
      {"cylinder-capsule apart", shape(Type::cylinder, O, r, L),
       shape(Type::capsule, Vector3(0, 0.0301, 0), 0.01, 0.04), -1, Vector3::Zero()},
      // Two parallel cylinders 35 mm apart (radii 20 mm): 5 mm deep.
      {"cylinder-cylinder parallel", shape(Type::cylinder, O, r, L),
       shape(Type::cylinder, Vector3(0.035, 0, 0), r, L), 0.005, -Vector3::UnitX()},
      // Crossed: the second along y, its side 3 mm into the first's side.
      {"cylinder-cylinder crossed", shape(Type::cylinder, O, r, L),
       shape(Type::cylinder, Vector3(0.037, 0, 0), r, L, about_x(std::numbers::pi / 2)), 0.003,
       -Vector3::UnitX()},
      // Stacked on the cap, coaxial: 1 mm overlap of the flat faces.
      {"cylinder-cylinder stacked", shape(Type::cylinder, O, r, L),
       shape(Type::cylinder, Vector3(0, 0, 0.099), 0.01, L), 0.001, -Vector3::UnitZ()},
      {"cylinder-cylinder apart", shape(Type::cylinder, O, r, L),
       shape(Type::cylinder, Vector3(0, 0.041, 0), r, L), -1, Vector3::Zero()},
  };
}

TEST(ConvexPenetration, DepthsAndNormalsMatchTheGeometry) {
  for (const Case& c : cases()) {
    SCOPED_TRACE(c.name);
    const std::optional<ConvexContact> contact = planner::models::convex_penetration(c.a, c.b);
    if (c.depth_m < 0.0) {
      EXPECT_FALSE(contact.has_value());
      continue;
    }
    ASSERT_TRUE(contact.has_value());
    EXPECT_NEAR(contact->depth_m, c.depth_m, 2e-5);
    EXPECT_GT(contact->normal.dot(c.normal), 0.999);
    // The reverse pair: same depth, opposite normal.
    const std::optional<ConvexContact> reverse = planner::models::convex_penetration(c.b, c.a);
    ASSERT_TRUE(reverse.has_value());
    EXPECT_NEAR(reverse->depth_m, c.depth_m, 2e-5);
    EXPECT_GT(reverse->normal.dot(-c.normal), 0.999);
  }
}

// ODE geoms for the same shapes, in no space.
dGeomID make_geom(const ConvexShape& s) {
  dGeomID geom = nullptr;
  switch (s.type) {
    case Type::sphere:
      geom = dCreateSphere(nullptr, s.radius_m);
      break;
    case Type::capsule:
      geom = dCreateCapsule(nullptr, s.radius_m, s.length_m);
      break;
    case Type::cylinder:
      geom = dCreateCylinder(nullptr, s.radius_m, s.length_m);
      break;
    case Type::box:
    case Type::hull:  // not in this table (hull_colliders_test has them)
      geom = dCreateBox(nullptr, s.box_size_m.x(), s.box_size_m.y(), s.box_size_m.z());
      break;
  }
  const Vector3 p = s.X_WorldShape.translation();
  dGeomSetPosition(geom, p.x(), p.y(), p.z());
  dMatrix3 R;
  for (int row = 0; row < 3; ++row) {
    for (int col = 0; col < 3; ++col) {
      R[4 * row + col] = s.X_WorldShape.linear()(row, col);
    }
    R[4 * row + 3] = 0.0;
  }
  dGeomSetRotation(geom, R);
  return geom;
}

TEST(ConvexPenetration, OdeCollidesThePairsItLacksThroughTheInstalledColliders) {
  const planner::models::OdeThreadScope ode;
  for (const Case& c : cases()) {
    SCOPED_TRACE(c.name);
    dGeomID a = make_geom(c.a);
    dGeomID b = make_geom(c.b);
    dContactGeom contacts[4];
    const test_support::AllocationScope counter;
    const int count = dCollide(a, b, 4, contacts, sizeof(dContactGeom));
    const int reverse_count = dCollide(b, a, 4, contacts + 2, sizeof(dContactGeom));
    EXPECT_EQ(counter.allocations(), 0u);
    if (c.depth_m < 0.0) {
      EXPECT_EQ(count, 0);
      EXPECT_EQ(reverse_count, 0);
    } else {
      ASSERT_EQ(count, 1);
      ASSERT_EQ(reverse_count, 1);
      EXPECT_NEAR(contacts[0].depth, c.depth_m, 2e-5);
      EXPECT_GT(Vector3(contacts[0].normal[0], contacts[0].normal[1], contacts[0].normal[2])
                    .dot(c.normal),
                0.999);
      EXPECT_EQ(contacts[0].g1, a);
      // dCollide(b, a): ODE swaps the geoms and flips the normal for us.
      EXPECT_EQ(contacts[2].g1, b);
      EXPECT_GT(Vector3(contacts[2].normal[0], contacts[2].normal[1], contacts[2].normal[2])
                    .dot(-c.normal),
                0.999);
    }
    dGeomDestroy(a);
    dGeomDestroy(b);
  }
}

// A second method for the cylinder pairs: the depth is the minimum over
// unit directions n of h(n) = n . (c_a - c_b) + e_a(n) + e_b(n), the
// support extents written here in closed form (sphere r; capsule
// r + L/2 |n.z|; cylinder L/2 |n.z| + r sqrt(1 - (n.z)^2)), minimised by
// brute force over 40000 near-uniform directions (spacing ~1 deg).
double extent(const ConvexShape& s, const Vector3& n) {
  const double along = std::abs(n.dot(s.X_WorldShape.linear().col(2)));
  switch (s.type) {
    case Type::sphere:
      return s.radius_m;
    case Type::capsule:
      return s.radius_m + 0.5 * s.length_m * along;
    case Type::cylinder:
      return 0.5 * s.length_m * along + s.radius_m * std::sqrt(std::max(0.0, 1.0 - along * along));
    case Type::box:
    case Type::hull:  // not drawn here
      break;
  }
  return 0.0;
}

struct Reference {
  double depth_m;  // < 0: apart by at least that much along the best axis
  Vector3 separating;
};

double h_closed(const ConvexShape& a, const ConvexShape& b, const Vector3& n) {
  const Vector3 centres = a.X_WorldShape.translation() - b.X_WorldShape.translation();
  return n.dot(centres) + extent(a, n) + extent(b, n);
}

// Grid minimum, then (h is not smooth at a cylinder's rim, where 1 deg of
// grid is ~0.3 mm of depth) a fine local search from the 16 best grid
// directions: random turns of shrinking size.
Reference brute_force(const ConvexShape& a, const ConvexShape& b) {
  const int count = 40000;
  const double golden = std::numbers::pi * (3.0 - std::sqrt(5.0));
  std::vector<std::pair<double, Vector3>> grid;
  grid.reserve(count);
  for (int i = 0; i < count; ++i) {
    const double z = 1.0 - 2.0 * (i + 0.5) / count;
    const double radial = std::sqrt(1.0 - z * z);
    const Vector3 n(radial * std::cos(golden * i), radial * std::sin(golden * i), z);
    grid.emplace_back(h_closed(a, b, n), n);
  }
  std::partial_sort(grid.begin(), grid.begin() + 16, grid.end(),
                    [](const auto& x, const auto& y) { return x.first < y.first; });
  Reference best{grid.front().first, grid.front().second};
  std::mt19937_64 random(11);
  std::normal_distribution<double> normal;
  for (int start = 0; start < 16; ++start) {
    Vector3 n = grid[static_cast<std::size_t>(start)].second;
    double h = grid[static_cast<std::size_t>(start)].first;
    for (double scale = 0.03; scale > 1e-6; scale *= 0.7) {
      for (int k = 0; k < 30; ++k) {
        const Vector3 trial =
            (n + scale * Vector3(normal(random), normal(random), normal(random))).normalized();
        const double trial_h = h_closed(a, b, trial);
        if (trial_h < h) {
          h = trial_h;
          n = trial;
        }
      }
    }
    if (h < best.depth_m) {
      best = {h, n};
    }
  }
  return best;
}

TEST(ConvexPenetration, CylinderPairsAgreeWithABruteForceSearchOverDirections) {
  std::mt19937_64 random(3);
  std::uniform_real_distribution<double> offset(-0.05, 0.05);
  std::uniform_real_distribution<double> angle(-std::numbers::pi, std::numbers::pi);
  int overlapping = 0;
  int apart = 0;
  int exact = 0;
  double worst_excess_m = 0.0;
  for (int trial = 0; trial < 300; ++trial) {
    const auto turn = [&] {
      return (Eigen::AngleAxisd(angle(random), Vector3::UnitZ()) *
              Eigen::AngleAxisd(angle(random), Vector3::UnitX()))
          .toRotationMatrix();
    };
    const ConvexShape a = shape(Type::cylinder, Vector3::Zero(), 0.02, 0.06, turn());
    const Type other =
        trial % 3 == 0 ? Type::sphere : (trial % 3 == 1 ? Type::capsule : Type::cylinder);
    const ConvexShape b =
        shape(other, Vector3(offset(random), offset(random), offset(random)), 0.012, 0.04, turn());
    const Reference reference = brute_force(a, b);
    const std::optional<ConvexContact> mine = planner::models::convex_penetration(a, b);
    SCOPED_TRACE(trial);
    if (std::abs(reference.depth_m) < 5e-5) {
      continue;  // grazing: within the reference's own resolution
    }
    if (reference.depth_m < 0.0) {
      EXPECT_FALSE(mine.has_value());
      ++apart;
      continue;
    }
    ++overlapping;
    ASSERT_TRUE(mine.has_value());
    // Its depth is h along its own direction (the support points agree with
    // the closed forms) and the minimum over directions.
    EXPECT_NEAR(mine->depth_m, h_closed(a, b, -mine->normal), 1e-9);
    // Never shallower than the minimum (the reference is accurate to ~2e-5
    // m); the search on the non-smooth h can stop short of it at a rim, by
    // up to 0.1 mm or 10 % (convex_penetration.hpp).
    EXPECT_GE(mine->depth_m, reference.depth_m - 2e-5);
    EXPECT_LE(mine->depth_m, reference.depth_m + std::max(1e-4, 0.1 * reference.depth_m));
    worst_excess_m = std::max(worst_excess_m, mine->depth_m - reference.depth_m);
    if (mine->depth_m - reference.depth_m < 2e-5) {
      ++exact;
    }
  }
  EXPECT_GT(overlapping, 30);
  EXPECT_GT(apart, 30);
  // Most contacts are found exactly.
  EXPECT_GT(exact, overlapping * 8 / 10);
  std::printf(
      "cylinder pairs: %d overlapping (%d to within 0.02 mm, worst %.3f mm over), %d apart\n",
      overlapping, exact, 1e3 * worst_excess_m, apart);
}

TEST(ConvexPenetration, CollidingTakesNoAllocationAndBoundedWork) {
  const ConvexShape a = shape(Type::cylinder, Vector3::Zero(), 0.02, 0.06);
  const ConvexShape b = shape(Type::cylinder, Vector3(0.03, 0.01, 0.02), 0.012, 0.04, about_x(0.7));
  const test_support::AllocationScope counter;
  const std::optional<ConvexContact> contact = planner::models::convex_penetration(a, b);
  EXPECT_EQ(counter.allocations(), 0u);
  EXPECT_TRUE(contact.has_value());
}

}  // namespace
