// Stage-2 benchmarks (Barrett hand vs the built-in object set): closing
// checks per second on one core (approach + close + contacts + exact
// epsilon, stage-1 candidates as input), force-closure rate per object
// material, and the whole threaded planner's time to the first solution
// from a new approach direction with the lift-test success of what it
// accepted, and what the 6-D stage-1 energy does to the force-closure and
// acceptance rates against the default 3-D one. Counters carry the figures;
// wall times are those of the runs.
#include <benchmark/benchmark.h>

#include <string>
#include <thread>
#include <vector>

#include "planner/online/stage2_bench.hpp"
#include "planner/online/std_thread_executor.hpp"
#include "third_party_comparison.hpp"

namespace {

using planner::online::Stage2Bench;
using planner::online::Stage2BenchOptions;

using ThreadExecutor = planner::online::StdThreadExecutor;
using planner::models::MeshLinkCollision;

void BM_ClosingChecks(benchmark::State& state, const char* object) {
  Stage2BenchOptions options;
  if (object != nullptr) {
    options.objects = {object};
  }
  Stage2Bench result;
  for (auto _ : state) {
    result = planner::online::measure_stage2_closings(options);
  }
  state.counters["closings_per_cpu_s"] = result.stage2_closings_per_s;
  state.counters["closings_per_wall_s"] = result.stage2_closings_per_wall_s;
  state.counters["closings"] = static_cast<double>(result.stage2_closings_timed);
  for (const auto& rate : result.force_closure_by_material) {
    if (rate.closings > 0) {
      state.counters["fc_rate_" + rate.material] = rate.force_closure_rate;
    }
  }
}
BENCHMARK_CAPTURE(BM_ClosingChecks, cylinder, "cylinder")->Iterations(1)->Unit(benchmark::kSecond);
BENCHMARK_CAPTURE(BM_ClosingChecks, mug, "mug")->Iterations(1)->Unit(benchmark::kSecond);
BENCHMARK_CAPTURE(BM_ClosingChecks, object_set, nullptr)->Iterations(1)->Unit(benchmark::kSecond);

// Issue 5: stage-1 candidates from the default 3-D force space and the 6-D
// wrench space (same seeds and counts), each closed once, default material.
void BM_EnergySpaceEffect(benchmark::State& state) {
  planner::online::EnergySpaceComparison result;
  for (auto _ : state) {
    result = planner::online::measure_energy_space_effects(Stage2BenchOptions{});
  }
  for (const auto* effect : {&result.force_3d, &result.wrench_6d}) {
    const std::string prefix = effect->space + "_";
    state.counters[prefix + "candidates"] = static_cast<double>(effect->candidates);
    state.counters[prefix + "closings"] = static_cast<double>(effect->closings);
    state.counters[prefix + "fc_rate"] = effect->force_closure_rate;
    state.counters[prefix + "accepted_rate"] = effect->accepted_rate;
    state.counters[prefix + "stage1_cpu_ms_per_candidate"] =
        1e3 * effect->stage1_cpu_s_per_candidate;
  }
}
BENCHMARK(BM_EnergySpaceEffect)->Iterations(1)->Unit(benchmark::kSecond);

// Issue 19: the third-party BH8-282 mesh hand (../shared/models) closing
// from our Barrett's stage-1 candidates, its links as convex hulls (libccd)
// or as exact trimeshes (OPCODE trimesh-trimesh), and ours on the same
// candidates: time per closing (GraspCheck::check, CPU of this thread) and
// the force-closure rate. The candidates (collected outside the timing) are the same for the three.
enum class Closer { ours, bh282_hulls, bh282_trimesh };

void BM_ThirdPartyClosing(benchmark::State& state, const char* object, Closer closer) {
  if (!third_party::bh282_available()) {
    state.SkipWithError("the shared third-party models are absent");
    return;
  }
  const third_party::ClosingComparison comparison(object, 96);
  third_party::ClosingTally tally;
  for (auto _ : state) {
    tally = comparison.run(closer != Closer::ours, closer == Closer::bh282_trimesh
                                                       ? MeshLinkCollision::exact_trimesh
                                                       : MeshLinkCollision::convex_hull);
  }
  state.counters["cpu_ms_per_closing"] = tally.cpu_ms_per_closing();
  state.counters["closings"] = static_cast<double>(tally.closings);
  state.counters["converged"] = static_cast<double>(tally.converged);
  state.counters["invalid_start"] = static_cast<double>(tally.invalid_start);
  state.counters["force_closure"] = static_cast<double>(tally.force_closure);
  state.counters["fc_rate"] = tally.force_closure_rate();
}
BENCHMARK_CAPTURE(BM_ThirdPartyClosing, cylinder_ours, "cylinder", Closer::ours)
    ->Iterations(1)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_ThirdPartyClosing, cylinder_bh282_hulls, "cylinder", Closer::bh282_hulls)
    ->Iterations(1)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_ThirdPartyClosing, cylinder_bh282_trimesh, "cylinder", Closer::bh282_trimesh)
    ->Iterations(1)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_ThirdPartyClosing, mug_ours, "mug", Closer::ours)
    ->Iterations(1)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_ThirdPartyClosing, mug_bh282_hulls, "mug", Closer::bh282_hulls)
    ->Iterations(1)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_ThirdPartyClosing, mug_bh282_trimesh, "mug", Closer::bh282_trimesh)
    ->Iterations(1)
    ->Unit(benchmark::kMillisecond);

void BM_TimeToFirstSolution(benchmark::State& state) {
  Stage2BenchOptions options;
  Stage2Bench result;
  for (auto _ : state) {
    ThreadExecutor executor;
    result = Stage2Bench{};
    planner::online::measure_time_to_first_solution(executor, options, result);
  }
  state.counters["median_ms"] = 1e3 * result.time_to_first_solution_s_median;
  state.counters["p95_ms"] = 1e3 * result.time_to_first_solution_s_p95;
  state.counters["runs"] = static_cast<double>(result.runs);
  state.counters["solved"] = static_cast<double>(result.runs_solved);
  state.counters["lift_success_rate"] = result.lift_success_rate;
  state.counters["lift_tests"] = static_cast<double>(result.lift_tests);
}
BENCHMARK(BM_TimeToFirstSolution)->Iterations(1)->Unit(benchmark::kSecond);

}  // namespace

BENCHMARK_MAIN();
