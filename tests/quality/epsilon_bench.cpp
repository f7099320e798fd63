// Google Benchmark: epsilon per call, fast expanding polytope vs Qhull, for
// 3, 4, 6, 8 and 16 contacts x 8 edges (6-D L1 GWS), the volume path, and the
// stage-1 3-D force-only epsilon of 19 contacts x 8 edges.
// Run: build-quality/tests/bin/epsilon_bench --benchmark_repetitions=5
//        --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include <random>
#include <vector>

#include "planner/quality/expanding_polytope.hpp"
#include "planner/quality/qhull_quality.hpp"
#include "random_grasps.hpp"

namespace {

using namespace planner::quality;

// 16 force-closure grasps of `contacts` contacts (mu 0.5), seeded.
std::vector<std::vector<Wrench>> closed_grasps(int contacts) {
  std::mt19937 random(static_cast<unsigned>(contacts));
  ExpandingPolytope<6> check(static_cast<std::size_t>(contacts) * 8);
  std::vector<std::vector<Wrench>> grasps;
  while (grasps.size() < 16) {
    auto wrenches = quality_test::wrenches_of(quality_test::random_grasp(random, contacts, 0.5),
                                              WrenchFrame{}, 8);
    if (is_closed(check.epsilon(wrenches))) {
      grasps.push_back(std::move(wrenches));
    }
  }
  return grasps;
}

void BM_EpsilonFast(benchmark::State& state) {
  const auto grasps = closed_grasps(static_cast<int>(state.range(0)));
  ExpandingPolytope<6> fast(grasps[0].size());
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(fast.epsilon(grasps[i++ % grasps.size()]).epsilon);
  }
}

void BM_EpsilonAndVolumeFast(benchmark::State& state) {
  const auto grasps = closed_grasps(static_cast<int>(state.range(0)));
  ExpandingPolytope<6> fast(grasps[0].size());
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(fast.epsilon_and_volume(grasps[i++ % grasps.size()]).volume);
  }
}

void BM_EpsilonQhull(benchmark::State& state) {
  const auto grasps = closed_grasps(static_cast<int>(state.range(0)));
  QhullQuality qhull;
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(qhull.epsilon_and_volume<6>(grasps[i++ % grasps.size()]).epsilon);
  }
}

void BM_ForceEpsilon19Contacts(benchmark::State& state) {
  std::mt19937 random(19);
  std::vector<std::vector<Force>> sets;
  for (int i = 0; i < 16; ++i) {
    sets.push_back(quality_test::forces_of(quality_test::random_grasp(random, 19, 0.5), 8));
  }
  ExpandingPolytope<3> fast(19 * 8);
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(fast.epsilon(sets[i++ % sets.size()]).epsilon);
  }
}

void BM_ForceEpsilon19ContactsQhull(benchmark::State& state) {
  std::mt19937 random(19);
  std::vector<std::vector<Force>> sets;
  for (int i = 0; i < 16; ++i) {
    sets.push_back(quality_test::forces_of(quality_test::random_grasp(random, 19, 0.5), 8));
  }
  QhullQuality qhull;
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(qhull.epsilon_and_volume<3>(sets[i++ % sets.size()]).epsilon);
  }
}

BENCHMARK(BM_EpsilonFast)->Arg(3)->Arg(4)->Arg(6)->Arg(8)->Arg(16)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_EpsilonQhull)->Arg(3)->Arg(4)->Arg(6)->Arg(8)->Arg(16)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_EpsilonAndVolumeFast)
    ->Arg(3)
    ->Arg(4)
    ->Arg(6)
    ->Arg(8)
    ->Arg(16)
    ->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_ForceEpsilon19Contacts)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_ForceEpsilon19ContactsQhull)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
