// The signed-distance grid against brute-force exact distances on random
// points within 5 cm of the surface (the accuracy the stage-1 energy needs).
#include "planner/models/signed_distance_field.hpp"

#include <gtest/gtest.h>

#include <random>

#include "planner/models/mesh_distance.hpp"
#include "planner/models/object_set.hpp"
#include "planner/models/primitives.hpp"
#include "test_support/allocation_counter.hpp"

namespace planner::models {
namespace {

constexpr double kAccuracy_m = 0.0005;
constexpr double kBand_m = 0.05;

struct Comparison {
  double max_error_m = 0.0;
  int samples = 0;
  int sign_errors = 0;
};

// Random points in the grid, kept when the exact distance is within the band.
Comparison compare(const TriangleMesh& mesh, const SignedDistanceField& field, int wanted,
                   unsigned seed) {
  std::mt19937 random(seed);
  const Aabb box = bounds(mesh);
  std::uniform_real_distribution<double> ux(box.min.x() - kBand_m, box.max.x() + kBand_m);
  std::uniform_real_distribution<double> uy(box.min.y() - kBand_m, box.max.y() + kBand_m);
  std::uniform_real_distribution<double> uz(box.min.z() - kBand_m, box.max.z() + kBand_m);
  Comparison result;
  while (result.samples < wanted) {
    const Vector3 p(ux(random), uy(random), uz(random));
    const MeshDistance exact = exact_signed_distance(mesh, p);
    if (std::abs(exact.signed_distance_m) > kBand_m) {
      continue;
    }
    const double approx = field.distance(p);
    result.max_error_m = std::max(result.max_error_m, std::abs(approx - exact.signed_distance_m));
    if ((approx < 0) != (exact.signed_distance_m < 0) &&
        std::abs(exact.signed_distance_m) > 0.001) {
      ++result.sign_errors;
    }
    ++result.samples;
  }
  return result;
}

TEST(SignedDistanceField, ExactDistanceOfABoxIsClosedForm) {
  const TriangleMesh box = make_box(Vector3(0.1, 0.1, 0.1));
  EXPECT_NEAR(exact_signed_distance(box, Vector3(0.0, 0.0, 0.08)).signed_distance_m, 0.03, 1e-12);
  EXPECT_NEAR(exact_signed_distance(box, Vector3(0.0, 0.0, 0.01)).signed_distance_m, -0.04, 1e-12);
  EXPECT_NEAR(exact_signed_distance(box, Vector3(0.08, 0.08, 0.0)).signed_distance_m,
              std::sqrt(2.0) * 0.03, 1e-12);
}

class SdfAccuracy : public ::testing::TestWithParam<const char*> {};

TEST_P(SdfAccuracy, WithinHalfAMillimetreOfExactNearTheSurface) {
  const ObjectModel object = make_builtin_object(GetParam());
  const SignedDistanceField field(object.mesh);
  const Comparison result = compare(object.mesh, field, 400, 7);
  EXPECT_LE(result.max_error_m, kAccuracy_m) << GetParam();
  EXPECT_EQ(result.sign_errors, 0) << GetParam();
  RecordProperty("max_error_mm", std::to_string(result.max_error_m * 1000.0));
}

INSTANTIATE_TEST_SUITE_P(BuiltinObjects, SdfAccuracy,
                         ::testing::Values("box", "sphere", "cylinder", "torus", "mug", "glass",
                                           "bottle"));

// Reported by stage 1: the built-in box once gave -0.0432 here, a point
// 4.3 cm outside, beside and above its top edge (y = -0.04, z = 0.12).
TEST(SignedDistanceField, PointBesideTheBoxTopEdgeIsOutside) {
  const ObjectModel object = make_builtin_object("box");
  const SignedDistanceField field(object.mesh);
  const Vector3 p(-1e-17, -0.0815, 0.1319);
  const double exact = exact_signed_distance(object.mesh, p).signed_distance_m;
  EXPECT_GT(exact, 0.04);
  EXPECT_NEAR(field.distance(p), exact, kAccuracy_m);
  EXPECT_GT(field.coarse_distance(p), 0.0);
}

TEST(SignedDistanceField, NormalPointsAwayFromTheSurface) {
  const SignedDistanceField field(make_sphere(0.05, 64, 32));
  const Vector3 p(0.03, 0.04, 0.05);  // |p| = 0.0707
  Vector3 normal;
  const double d = field.distance_and_normal(p, normal);
  EXPECT_NEAR(d, p.norm() - 0.05, 0.0005);
  EXPECT_GT(normal.dot(p.normalized()), 0.999);
  EXPECT_NEAR(field.closest_point(p).norm(), 0.05, 0.0005);
}

TEST(SignedDistanceField, QueriesOutsideTheGridStayMonotone) {
  const SignedDistanceField field(make_box(Vector3(0.1, 0.1, 0.1)), SdfOptions{0.004, 0.02});
  EXPECT_NEAR(field.distance(Vector3(0.0, 0.0, 0.5)), 0.45, 0.002);
  EXPECT_GT(field.distance(Vector3(0.0, 0.0, 1.0)), field.distance(Vector3(0.0, 0.0, 0.5)));
}

TEST(SignedDistanceField, QueriesAllocateNothing) {
  const SignedDistanceField field(make_sphere(0.05));
  Vector3 normal;
  double sum = 0.0;
  test_support::AllocationScope scope;
  for (int i = 0; i < 1000; ++i) {
    sum += field.distance_and_normal(Vector3(0.001 * i, 0.0, 0.0), normal);
  }
  EXPECT_EQ(scope.allocations(), 0u);
  EXPECT_TRUE(std::isfinite(sum));
}

}  // namespace
}  // namespace planner::models
