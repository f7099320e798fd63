// Stage-1 benchmarks (Barrett hand, one core): evaluations (legality +
// energy) per second against a primitive and a ~4,000-triangle mesh, and
// per mesh over 4 approaches (cylinder, sphere, mug, airplane, bowl), with the
// default 3-D and the optional 6-D potential quality, and annealing
// convergence (steps and time to the first negative-energy candidate) over
// the built-in objects x 8 approach directions.
#include "planner/search/stage1_bench.hpp"

#include <benchmark/benchmark.h>

namespace {

using planner::search::PotentialQualitySpace;

void report_throughput(benchmark::State& state, PotentialQualitySpace space) {
  planner::search::Stage1ThroughputOptions options;
  options.space = space;
  options.steps = space == PotentialQualitySpace::force_3d ? 20000 : 2000;
  options.steps_per_approach = space == PotentialQualitySpace::force_3d ? 5000 : 500;
  planner::search::Stage1Throughput result;
  for (auto _ : state) {
    result = planner::search::measure_stage1_throughput(options);
  }
  state.counters["evals_per_s_primitive"] = result.stage1_evals_per_s;
  state.counters["evals_per_s_mesh"] = result.stage1_evals_per_s_mesh;
  state.counters["evals_per_cpu_s_primitive"] = result.stage1_evals_per_cpu_s;
  state.counters["evals_per_cpu_s_mesh"] = result.stage1_evals_per_cpu_s_mesh;
  state.counters["mesh_triangles"] = static_cast<double>(result.mesh_triangles);
  state.counters["legal_fraction"] = result.legal_fraction;
  state.counters["ode_query_fraction"] = result.ode_query_fraction;
  for (const planner::search::Stage1MeshThroughput& mesh : result.meshes) {
    state.counters["evals_per_cpu_s_" + mesh.mesh] = mesh.evals_per_cpu_s;
    state.counters["legal_fraction_" + mesh.mesh] = mesh.legal_fraction;
  }
}

void BM_Stage1Evaluations3D(benchmark::State& state) {
  report_throughput(state, PotentialQualitySpace::force_3d);
}
BENCHMARK(BM_Stage1Evaluations3D)->Iterations(1)->Unit(benchmark::kSecond);

void BM_Stage1Evaluations6D(benchmark::State& state) {
  report_throughput(state, PotentialQualitySpace::wrench_6d);
}
BENCHMARK(BM_Stage1Evaluations6D)->Iterations(1)->Unit(benchmark::kSecond);

void BM_Stage1Convergence(benchmark::State& state) {
  planner::search::Stage1Convergence result;
  for (auto _ : state) {
    result = planner::search::measure_stage1_convergence();
  }
  state.counters["runs"] = static_cast<double>(result.runs);
  state.counters["converged"] = static_cast<double>(result.converged);
  state.counters["median_steps"] = result.median_steps;
  state.counters["median_time_ms"] = 1e3 * result.median_time_s;
}
BENCHMARK(BM_Stage1Convergence)->Iterations(1)->Unit(benchmark::kSecond);

}  // namespace

BENCHMARK_MAIN();
