// Benchmarks of the planner's inner-loop model queries: Barrett forward
// kinematics (target <= 1 us), signed-distance queries (target: tens of ns)
// and the ODE hand-collision check. Run with
//   models_bench --benchmark_repetitions=10 --benchmark_report_aggregates_only=true
// and read the medians.
#include <benchmark/benchmark.h>

#include <array>
#include <filesystem>
#include <numbers>
#include <random>
#include <string>
#include <vector>

#include "planner/models/collision_world.hpp"
#include "planner/models/hand_loader.hpp"
#include "planner/models/object_set.hpp"
#include "planner/models/ode_thread.hpp"
#include "planner/models/signed_distance_field.hpp"
#include "test_support/random_posture.hpp"

namespace planner::models {
namespace {

const HandModel& barrett() {
  static const HandModel hand = load_hand("barrett");
  return hand;
}

Pose wrist_pose(double height_m) {
  Pose X_ObjectHand = Pose::Identity();
  X_ObjectHand.linear() = Eigen::AngleAxisd(std::numbers::pi, Vector3::UnitX()).toRotationMatrix();
  X_ObjectHand.translation() = Vector3(0.0, 0.0, height_m);
  return X_ObjectHand;
}

void BM_BarrettForwardKinematics(benchmark::State& state) {
  const HandModel& hand = barrett();
  std::vector<Pose> X_ObjectLink(hand.link_count());
  std::array<double, 4> dofs = {0.3, 0.8, 0.9, 1.0};
  const Pose X_ObjectHand = wrist_pose(0.2);
  for (auto _ : state) {
    dofs[1] += 1e-9;  // defeat hoisting
    benchmark::DoNotOptimize(hand.forward_kinematics(dofs, X_ObjectHand, X_ObjectLink));
    benchmark::ClobberMemory();
  }
}
BENCHMARK(BM_BarrettForwardKinematics);

void BM_BarrettEigengraspFkAndVirtualContacts(benchmark::State& state) {
  const HandModel& hand = barrett();
  std::vector<Pose> X_ObjectLink(hand.link_count());
  std::vector<SurfacePoint> contacts(hand.virtual_contacts().size());
  std::array<double, 4> dofs{};
  std::array<double, 2> amplitudes = {0.2, 0.4};
  const Pose X_ObjectHand = wrist_pose(0.2);
  for (auto _ : state) {
    amplitudes[0] += 1e-9;
    hand.amplitudes_to_dofs(amplitudes, dofs);
    hand.forward_kinematics(dofs, X_ObjectHand, X_ObjectLink);
    benchmark::DoNotOptimize(hand.virtual_contact_points(X_ObjectLink, contacts));
    benchmark::ClobberMemory();
  }
}
BENCHMARK(BM_BarrettEigengraspFkAndVirtualContacts);

// Points within 5 cm of the mug, drawn once.
struct SdfFixture {
  ObjectModel mug = make_builtin_object("mug");
  SignedDistanceField field{mug.mesh};
  std::vector<Vector3> points;
  SdfFixture() {
    std::mt19937 random(3);
    const Aabb box = bounds(mug.mesh);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    const Vector3 low = box.min - Vector3::Constant(0.05);
    const Vector3 size = box.max - box.min + Vector3::Constant(0.1);
    for (int i = 0; i < 4096; ++i) {
      points.push_back(low + size.cwiseProduct(Vector3(u(random), u(random), u(random))));
    }
  }
};
SdfFixture& sdf() {
  static SdfFixture fixture;
  return fixture;
}

void BM_SdfDistanceAndNormal(benchmark::State& state) {
  SdfFixture& fixture = sdf();
  std::size_t i = 0;
  Vector3 normal;
  for (auto _ : state) {
    benchmark::DoNotOptimize(fixture.field.distance_and_normal(fixture.points[i++ & 4095], normal));
    benchmark::DoNotOptimize(normal);
  }
}
BENCHMARK(BM_SdfDistanceAndNormal);

void BM_SdfCoarseDistance(benchmark::State& state) {
  SdfFixture& fixture = sdf();
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(fixture.field.coarse_distance(fixture.points[i++ & 4095]));
  }
}
BENCHMARK(BM_SdfCoarseDistance);

void BM_SdfBuildMug(benchmark::State& state) {
  const ObjectModel mug = make_builtin_object("mug");
  for (auto _ : state) {
    SignedDistanceField field(mug.mesh);
    benchmark::DoNotOptimize(field.node_count());
  }
}
BENCHMARK(BM_SdfBuildMug)->Unit(benchmark::kMillisecond)->Iterations(2);

// Barrett over the mug; arg 0 = clear (palm 3 cm above the rim), 1 = palm
// touching the rim (collision found).
void BM_BarrettMugHandCollides(benchmark::State& state) {
  OdeThreadScope ode;
  const HandModel& hand = barrett();
  const ObjectModel mug = make_builtin_object("mug");
  CollisionWorld world(hand, mug);
  std::vector<Pose> X_ObjectLink(hand.link_count());
  const double palm_height_m = state.range(0) == 0 ? 0.095 + 0.03 : 0.094;
  hand.forward_kinematics(std::array<double, 4>{0.0, 0.5, 0.5, 0.5},
                          wrist_pose(palm_height_m + 0.0835), X_ObjectLink);
  bool hit = false;
  for (auto _ : state) {
    hit = world.hand_collides(X_ObjectLink);
    benchmark::DoNotOptimize(hit);
  }
  state.counters["collides"] = hit ? 1 : 0;
}
BENCHMARK(BM_BarrettMugHandCollides)->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond);

void BM_BarrettMugContacts(benchmark::State& state) {
  OdeThreadScope ode;
  const HandModel& hand = barrett();
  const ObjectModel mug = make_builtin_object("mug");
  CollisionWorld world(hand, mug);
  std::vector<Pose> X_ObjectLink(hand.link_count());
  hand.forward_kinematics(std::array<double, 4>{0.0, 0.5, 0.5, 0.5}, wrist_pose(0.094 + 0.0835),
                          X_ObjectLink);
  std::array<CollisionContact, 128> contacts{};
  std::size_t count = 0;
  for (auto _ : state) {
    count = world.contacts(X_ObjectLink, kAllLinks, contacts);
    benchmark::DoNotOptimize(count);
  }
  state.counters["contacts"] = static_cast<double>(count);
}
BENCHMARK(BM_BarrettMugContacts)->Unit(benchmark::kMicrosecond);

// Issue 19: the third-party BH8-282 mesh hand (../shared/models) against
// the mug, its links as convex hulls (arg 0, libccd) or exact trimeshes
// (arg 0 = 1, OPCODE trimesh-trimesh); arg 1: 0 = hand_collides, 1 =
// contacts(). 64 fixed random postures around the mug (about half touch
// it or the table); items = postures, so the time per item is one query.
void BM_Bh282MugCollision(benchmark::State& state) {
  const std::string shared = std::string(HAND_SHARED_DIR) + "/models";
  const std::string urdf = shared + "/barrett_hand_description/urdf/bh282.urdf";
  if (!std::filesystem::exists(urdf)) {
    state.SkipWithError("the shared third-party models are absent");
    return;
  }
  OdeThreadScope ode;
  const HandModel hand = load_hand(urdf, PackagePath({shared}));
  const ObjectModel mug = make_builtin_object("mug");
  CollisionWorldOptions options;
  options.mesh_links =
      state.range(0) == 0 ? MeshLinkCollision::convex_hull : MeshLinkCollision::exact_trimesh;
  CollisionWorld world(hand, mug, options);
  std::mt19937_64 random(19);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::normal_distribution<double> normal;
  std::vector<std::vector<Pose>> postures;
  for (int i = 0; i < 64; ++i) {
    std::vector<double> dofs(hand.dof_count());
    test_support::random_dofs(hand, random, unit, dofs);
    Pose X_ObjectHand = Pose::Identity();
    X_ObjectHand.linear() = test_support::random_rotation(random, normal);
    X_ObjectHand.translation() = Vector3(0.16 * (unit(random) - 0.5), 0.16 * (unit(random) - 0.5),
                                         0.05 + 0.12 * unit(random));
    std::vector<Pose> X_ObjectLink(hand.link_count());
    hand.forward_kinematics(dofs, X_ObjectHand, X_ObjectLink);
    postures.push_back(std::move(X_ObjectLink));
  }
  std::array<CollisionContact, 128> contacts{};
  std::size_t found = 0;
  for (auto _ : state) {
    found = 0;
    for (const std::vector<Pose>& X_ObjectLink : postures) {
      found += state.range(1) == 0 ? (world.hand_collides(X_ObjectLink) ? 1 : 0)
                                   : world.contacts(X_ObjectLink, kAllLinks, contacts);
    }
    benchmark::DoNotOptimize(found);
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()) * 64);
  state.counters[state.range(1) == 0 ? "colliding_postures" : "contacts"] =
      static_cast<double>(found);
}
BENCHMARK(BM_Bh282MugCollision)
    ->ArgNames({"trimesh", "contacts"})
    ->Args({0, 0})
    ->Args({1, 0})
    ->Args({0, 1})
    ->Args({1, 1})
    ->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace planner::models

BENCHMARK_MAIN();
