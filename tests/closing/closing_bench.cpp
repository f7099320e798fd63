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

namespace {

using planner::online::Stage2Bench;
using planner::online::Stage2BenchOptions;

using ThreadExecutor = planner::online::StdThreadExecutor;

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
