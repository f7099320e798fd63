// Stage-1 throughput and convergence figures for `grasp-tool bench --json`
// and tests/search/stage1_bench. Not real-time code: loads the Barrett hand
// and the built-in objects, builds distance fields, and times with
// std::chrono::steady_clock on the calling thread (one core).
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "planner/models/object_model.hpp"
#include "planner/search/potential_quality_energy.hpp"

namespace planner::search {

struct Stage1ThroughputOptions {
  std::size_t steps = 20000;        // annealing steps timed per object
  std::size_t warm_up_steps = 500;  // not timed
  std::uint64_t seed = 1;
  PotentialQualitySpace space = PotentialQualitySpace::force_3d;
  // The per-mesh runs (Stage1Throughput::meshes): this many approaches
  // (bench_reference_pose directions spread evenly round the object), each
  // timed over steps_per_approach steps after warm_up_steps.
  int approaches = 4;
  std::size_t steps_per_approach = 5000;
};

// Stage 1 against one mesh over several approaches, summed.
struct Stage1MeshThroughput {
  std::string mesh;
  std::size_t triangles = 0;
  bool convex = false;
  int approaches = 0;
  std::uint64_t steps = 0;
  std::uint64_t evaluations = 0;  // placed hands checked for legality
  std::uint64_t legal = 0;        // of which legal (the energy ran on these)
  std::uint64_t rejected = 0;     // of which illegal: evaluations - legal
  std::uint64_t ode_queries = 0;  // evaluations the cheap tests left to ODE
  double evals_per_s = 0.0;       // per wall second
  double evals_per_cpu_s = 0.0;   // per second of this thread's CPU time: one core
  double legal_fraction = 0.0;
  double ode_query_fraction = 0.0;
};

struct Stage1Throughput {
  // Evaluations = placed hands checked for legality (the energy runs on the
  // legal ones), counted by the annealer over `steps` steps, per wall second.
  double stage1_evals_per_s = 0.0;       // built-in "cylinder" (a primitive, 192 triangles)
  double stage1_evals_per_s_mesh = 0.0;  // a 3,968-triangle mesh (sphere 64 x 32)
  // The same per second of this thread's CPU time: what one core does when
  // the machine is shared (wall-clock rates fall with the load).
  double stage1_evals_per_cpu_s = 0.0;
  double stage1_evals_per_cpu_s_mesh = 0.0;
  std::size_t primitive_triangles = 0;
  std::size_t mesh_triangles = 0;
  double legal_fraction = 0.0;      // of the primitive run's evaluations
  double ode_query_fraction = 0.0;  // evaluations that needed ODE (primitive run)
  // The primitive and the sphere again, then non-convex solids: the mug
  // (open cup and handle), the airplane, a thick-walled bowl (make_bowl),
  // each over options.approaches approaches.
  std::vector<Stage1MeshThroughput> meshes;
};

// The meshes of Stage1Throughput::meshes, in that order: the built-in
// cylinder, a 64 x 32 UV sphere (r 5 cm) and a thick-walled bowl
// (make_bowl, 14 cm across, 8 mm walls) on the cylinder's table, and the
// built-in mug and airplane with their supports.
struct Stage1BenchObject {
  models::ObjectModel object;
  bool convex = false;
};
std::vector<Stage1BenchObject> stage1_bench_objects();

// The user's wrist 12 cm from the object along the approach, approaching the
// object's centre from above at 45 degrees, azimuth `direction` x 45 deg.
// For the mug, direction 0 faces the handle.
Pose bench_reference_pose(const models::ObjectModel& object, int direction);

Stage1Throughput measure_stage1_throughput(const Stage1ThroughputOptions& options = {});

struct Stage1ConvergenceOptions {
  std::size_t max_steps = 4000;  // per run; a run that finds nothing counts as not converged
  int directions = 8;
  std::uint64_t seed = 1;
};

struct Stage1Convergence {
  std::size_t runs = 0;
  std::size_t converged = 0;  // runs with a negative-energy candidate within max_steps
  std::size_t max_steps = 0;  // the step limit of every run
  double median_steps = 0.0;  // over converged runs only (biased low when some never converge)
  double median_time_s = 0.0;
  // Over all runs, a run that never reached a negative energy counted at
  // max_steps, and its time as longer than any converged run's (censored).
  // The lower median (the ceil(runs/2)-th smallest), so it is a measured
  // value exactly when at least half the runs converged; otherwise it is
  // max_steps or infinity, and callers should not report it as the median.
  double median_steps_censored = 0.0;
  double median_cpu_s_censored = 0.0;  // this thread's CPU time, the same runs
};

// Steps and time until the first candidate with negative energy (potential
// force closure), over every built-in object x `directions` approaches.
// Wall time (median_time_s) and this thread's CPU time (median_cpu_s_censored).
Stage1Convergence measure_stage1_convergence(const Stage1ConvergenceOptions& options = {});

}  // namespace planner::search
