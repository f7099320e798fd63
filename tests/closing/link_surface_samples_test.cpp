// Link surface samples and their clusters: every sample in exactly one
// cluster, clusters no larger than asked, every sample inside its cluster's
// sphere and the link's with its cluster's cover to spare; the cover holds
// for points of the true surface (links coarsened to their point budget
// included), so the closer's clearance never exceeds a true distance.
#include "planner/closing/link_surface_samples.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <memory>
#include <random>
#include <vector>

#include "planner/models/hand_loader.hpp"
#include "planner/models/primitives.hpp"

namespace {

using planner::Pose;
using planner::Vector3;
using planner::closing::LinkSamples;
using planner::closing::LinkSurfaceSamples;
using planner::closing::SampleCluster;
using planner::models::CollisionShape;

TEST(LinkSurfaceSamples, ClustersPartitionEveryLinksSamples) {
  constexpr double kSpacing_m = 0.004;
  constexpr std::size_t kClusterSize = 16;
  for (const char* name : {"barrett", "human", "dlr", "robonaut"}) {
    const planner::models::HandModel hand = planner::models::load_hand(name);
    const LinkSurfaceSamples samples(hand, kSpacing_m, 256, kClusterSize);
    for (std::size_t l = 0; l < samples.link_count(); ++l) {
      const LinkSamples& link = samples.link(l);
      std::size_t next = 0;
      for (const SampleCluster& cluster : link.clusters) {
        ASSERT_EQ(cluster.begin, next) << name << " link " << l;
        ASSERT_GT(cluster.end, cluster.begin);
        EXPECT_LE(cluster.end - cluster.begin, kClusterSize);
        for (std::size_t i = cluster.begin; i < cluster.end; ++i) {
          EXPECT_LE((link.points_Link[i] - cluster.center_Link).norm() + cluster.cover_m,
                    cluster.radius_m + 1e-12);
          EXPECT_LE((link.points_Link[i] - link.center_Link).norm() + cluster.cover_m,
                    link.radius_m + 1e-12);
        }
        next = cluster.end;
      }
      EXPECT_EQ(next, link.points_Link.size()) << name << " link " << l;
      if (link.points_Link.size() > kClusterSize) {
        EXPECT_GE(link.clusters.size(), 2u);
      }
    }
  }
}

TEST(LinkSurfaceSamples, RejectsAnEmptyClusterSize) {
  const planner::models::HandModel hand = planner::models::load_hand("barrett");
  EXPECT_THROW(LinkSurfaceSamples(hand, 0.004, 256, 0), std::invalid_argument);
}

Vector3 uniform_in_box(std::mt19937_64& random, const Vector3& half_m) {
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  return Vector3(unit(random), unit(random), unit(random)).cwiseProduct(half_m);
}

// Random points on a shape's true surface (link frame), as many per shape.
std::vector<Vector3> true_surface_points_Link(const CollisionShape& shape, std::size_t count,
                                              std::mt19937_64& random) {
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::normal_distribution<double> normal(0.0, 1.0);
  std::vector<Vector3> points_Shape;
  auto on_sphere = [&](double radius_m) -> Vector3 {
    const Vector3 v(normal(random), normal(random), normal(random));
    return radius_m * v.normalized();
  };
  for (std::size_t n = 0; n < count; ++n) {
    const double r = shape.radius_m;
    const double half_length = 0.5 * shape.length_m;
    switch (shape.type) {
      case CollisionShape::Type::box: {
        Vector3 p = uniform_in_box(random, 0.5 * shape.box_size_m);
        const int axis = static_cast<int>(n % 3);
        p[axis] = (n % 2 == 0 ? 0.5 : -0.5) * shape.box_size_m[axis];
        points_Shape.push_back(p);
        break;
      }
      case CollisionShape::Type::sphere:
        points_Shape.push_back(on_sphere(r));
        break;
      case CollisionShape::Type::cylinder:
      case CollisionShape::Type::capsule: {
        const double angle = 2.0 * M_PI * unit(random);
        const double side = n % 2 == 0 ? 1.0 : -1.0;
        if (n % 3 == 0) {
          points_Shape.emplace_back(r * std::cos(angle), r * std::sin(angle),
                                    half_length * (2.0 * unit(random) - 1.0));
        } else if (shape.type == CollisionShape::Type::cylinder) {
          const double rho = r * std::sqrt(unit(random));
          points_Shape.emplace_back(rho * std::cos(angle), rho * std::sin(angle),
                                    side * half_length);
        } else {
          Vector3 p = on_sphere(r);
          p.z() = side * (std::abs(p.z()) + half_length);
          points_Shape.push_back(p);
        }
        break;
      }
      case CollisionShape::Type::mesh: {
        const auto& triangle = shape.mesh->triangles[n % shape.mesh->triangles.size()];
        double u = unit(random);
        double v = unit(random);
        if (u + v > 1.0) {
          u = 1.0 - u;
          v = 1.0 - v;
        }
        const Vector3& a = shape.mesh->vertices_m[triangle[0]];
        const Vector3& b = shape.mesh->vertices_m[triangle[1]];
        const Vector3& c = shape.mesh->vertices_m[triangle[2]];
        points_Shape.push_back(a + u * (b - a) + v * (c - a));
        break;
      }
    }
  }
  std::vector<Vector3> points_Link;
  for (const Vector3& p_Shape : points_Shape) {
    points_Link.push_back(shape.X_LinkShape * p_Shape);
  }
  return points_Link;
}

// The smallest margin, over the link's clusters, by which p is inside the
// cover of one of the cluster's samples (negative: covered by none).
double cover_margin_m(const LinkSamples& link, const Vector3& p_Link) {
  double best = -std::numeric_limits<double>::infinity();
  for (const SampleCluster& cluster : link.clusters) {
    for (std::size_t i = cluster.begin; i < cluster.end; ++i) {
      best = std::max(best, cluster.cover_m - (p_Link - link.points_Link[i]).norm());
    }
  }
  return best;
}

void expect_true_surface_covered(const planner::models::HandModel& hand, double spacing_m) {
  const LinkSurfaceSamples samples(hand, spacing_m);
  std::mt19937_64 random(7);
  for (std::size_t l = 0; l < samples.link_count(); ++l) {
    double worst_m = std::numeric_limits<double>::infinity();
    for (const CollisionShape& shape : hand.links()[l].shapes) {
      for (const Vector3& p_Link : true_surface_points_Link(shape, 3000, random)) {
        worst_m = std::min(worst_m, cover_margin_m(samples.link(l), p_Link));
      }
    }
    if (!hand.links()[l].shapes.empty()) {
      EXPECT_GE(worst_m, -1e-12) << hand.name() << " link " << hand.links()[l].name;
    }
  }
}

TEST(LinkSurfaceSamples, RecordsTheCoarserSpacingOfALinkOverItsPointBudget) {
  constexpr double kSpacing_m = 0.006;
  const planner::models::HandModel hand = planner::models::load_hand("barrett");
  const LinkSurfaceSamples samples(hand, kSpacing_m);
  const LinkSamples& palm = samples.link(static_cast<std::size_t>(hand.link_index("palm")));
  EXPECT_LE(palm.points_Link.size(), 256u);
  EXPECT_GT(palm.spacing_m, 3.0 * kSpacing_m);
  for (const SampleCluster& cluster : palm.clusters) {
    EXPECT_GT(cluster.cover_m, 0.5 * palm.spacing_m);
  }
}

TEST(LinkSurfaceSamples, EveryTrueSurfacePointIsWithinItsClustersCoverOfASample) {
  for (const char* name : {"barrett", "human", "dlr", "robonaut"}) {
    expect_true_surface_covered(planner::models::load_hand(name), 0.006);
  }
}

// No hand we ship has curved or mesh shapes; the samplers' covers are
// checked on a Barrett with its finger links replaced by them.
TEST(LinkSurfaceSamples, CurvedAndMeshShapesAreCoveredToo) {
  planner::models::HandDescription description =
      planner::models::load_hand("barrett").description();
  std::vector<CollisionShape> shapes(6);
  shapes[0].type = CollisionShape::Type::sphere;
  shapes[0].radius_m = 0.017;
  shapes[1].type = CollisionShape::Type::cylinder;
  shapes[1].radius_m = 0.011;
  shapes[1].length_m = 0.05;
  shapes[2].type = CollisionShape::Type::capsule;
  shapes[2].radius_m = 0.009;
  shapes[2].length_m = 0.04;
  shapes[3].type = CollisionShape::Type::mesh;
  shapes[3].mesh = std::make_shared<const planner::models::TriangleMesh>(
      planner::models::make_box(Vector3(0.06, 0.025, 0.02)));
  shapes[4].type = CollisionShape::Type::mesh;
  shapes[4].mesh = std::make_shared<const planner::models::TriangleMesh>(
      planner::models::make_cylinder(0.012, 0.04, 10));
  shapes[5].type = CollisionShape::Type::sphere;
  shapes[5].radius_m = 0.05;  // coarsened to the point budget
  for (std::size_t i = 0; i < shapes.size(); ++i) {
    shapes[i].X_LinkShape.linear() =
        Eigen::AngleAxisd(0.3 * static_cast<double>(i + 1), Vector3(1.0, 2.0, 3.0).normalized())
            .toRotationMatrix();
    shapes[i].X_LinkShape.translation() = Vector3(0.01, -0.005, 0.02);
    description.links[i + 1].shapes = {shapes[i]};
  }
  expect_true_surface_covered(planner::models::HandModel(std::move(description)), 0.006);
}

// The clearance the closer steps by, against a sphere object whose distance
// to the palm box is known exactly, for random palm placements near it.
TEST(LinkClearanceLowerBound, NeverExceedsTheTrueDistanceFromThePalm) {
  const planner::models::HandModel hand = planner::models::load_hand("barrett");
  const LinkSurfaceSamples samples(hand, 0.006);
  const std::size_t palm_index = static_cast<std::size_t>(hand.link_index("palm"));
  const LinkSamples& palm = samples.link(palm_index);
  ASSERT_EQ(hand.links()[palm_index].shapes.size(), 1u);
  const CollisionShape& box = hand.links()[palm_index].shapes[0];
  const Vector3 half_m = 0.5 * box.box_size_m;
  std::mt19937_64 random(11);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::normal_distribution<double> normal(0.0, 1.0);
  const double enough_m = 0.010 / 0.9;  // the closer's default cap
  int trials = 0;
  int close_trials = 0;
  while (trials < 4000) {
    // The object's centre, in the box frame, outside the box and within 40 mm of it.
    const Vector3 q_Shape = uniform_in_box(random, half_m + Vector3::Constant(0.04));
    const double box_distance_m = (q_Shape.cwiseAbs() - half_m).cwiseMax(0.0).norm();
    if (box_distance_m <= 0.0) {
      continue;
    }
    const double object_radius_m = 0.05 * unit(random);
    const double true_distance_m = box_distance_m - object_radius_m;
    Pose X_ObjectLink = Pose::Identity();
    X_ObjectLink.linear() =
        Eigen::Quaterniond(normal(random), normal(random), normal(random), normal(random))
            .normalized()
            .toRotationMatrix();
    X_ObjectLink.translation() = -(X_ObjectLink.linear() * (box.X_LinkShape * q_Shape));
    auto distance = [object_radius_m](const Vector3& p_Object) {
      return p_Object.norm() - object_radius_m;
    };
    const double visited = planner::closing::link_clearance_lower_bound_m(
        palm, X_ObjectLink, distance, std::numeric_limits<double>::infinity());
    const double capped =
        planner::closing::link_clearance_lower_bound_m(palm, X_ObjectLink, distance, enough_m);
    ASSERT_LE(visited, true_distance_m + 1e-9) << "trial " << trials;
    ASSERT_LE(capped, true_distance_m + 1e-9) << "trial " << trials;
    close_trials += box_distance_m < 0.005 ? 1 : 0;
    ++trials;
  }
  EXPECT_GT(close_trials, 100);  // placements near the palm surface were tried
}

}  // namespace
