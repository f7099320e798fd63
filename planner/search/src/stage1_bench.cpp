#include "planner/search/stage1_bench.hpp"

#include <time.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <numbers>
#include <string>
#include <utility>
#include <vector>

#include "planner/models/hand_loader.hpp"
#include "planner/models/object_set.hpp"
#include "planner/models/ode_thread.hpp"
#include "planner/models/primitives.hpp"
#include "planner/search/hand_object_search.hpp"

namespace planner::search {

namespace {

using Clock = std::chrono::steady_clock;

double thread_cpu_s() {
  timespec now{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &now);
  return static_cast<double>(now.tv_sec) + 1e-9 * static_cast<double>(now.tv_nsec);
}

struct TimedRun {
  std::uint64_t steps = 0;
  std::uint64_t evaluations = 0;
  std::uint64_t legal = 0;
  std::uint64_t ode_queries = 0;
  double elapsed_s = 0.0;
  double cpu_s = 0.0;
};

TimedRun time_run(const models::HandModel& hand, const models::ObjectModel& object,
                  const models::SignedDistanceField& field, int direction, std::size_t steps,
                  const Stage1ThroughputOptions& options) {
  HandObjectSearchConfig config;
  config.stage1.seed = options.seed + static_cast<std::uint64_t>(direction);
  config.energy.space = options.space;
  HandObjectSearch search(hand, object, field, bench_reference_pose(object, direction), config);
  search.planner().step(options.warm_up_steps);
  const Stage1Statistics before = search.planner().statistics();
  const HandLegalityStatistics legality_before = search.legality().statistics();
  const auto start = Clock::now();
  const double cpu_start_s = thread_cpu_s();
  search.planner().step(steps);
  TimedRun run;
  run.cpu_s = thread_cpu_s() - cpu_start_s;
  run.elapsed_s = std::chrono::duration<double>(Clock::now() - start).count();
  const Stage1Statistics& after = search.planner().statistics();
  run.steps = after.steps - before.steps;
  run.evaluations = after.evaluations - before.evaluations;
  run.legal = after.legal_evaluations - before.legal_evaluations;
  run.ode_queries = search.legality().statistics().ode_queries - legality_before.ode_queries;
  return run;
}

double ratio(std::uint64_t part, std::uint64_t whole) {
  return whole > 0 ? static_cast<double>(part) / static_cast<double>(whole) : 0.0;
}

// Every approach of one mesh, summed: rates are total evaluations over total
// time, so an approach with more evaluations weighs more.
Stage1MeshThroughput time_mesh(const models::HandModel& hand, const models::ObjectModel& object,
                               bool convex, const Stage1ThroughputOptions& options) {
  const models::SignedDistanceField field(object.mesh);
  Stage1MeshThroughput result;
  result.mesh = object.name;
  result.triangles = object.mesh.triangles.size();
  result.convex = convex;
  result.approaches = std::max(options.approaches, 1);
  double elapsed_s = 0.0;
  double cpu_s = 0.0;
  for (int approach = 0; approach < result.approaches; ++approach) {
    // bench_reference_pose's directions are 45 deg apart.
    const int direction = approach * 8 / result.approaches;
    const TimedRun run =
        time_run(hand, object, field, direction, options.steps_per_approach, options);
    result.steps += run.steps;
    result.evaluations += run.evaluations;
    result.legal += run.legal;
    result.ode_queries += run.ode_queries;
    elapsed_s += run.elapsed_s;
    cpu_s += run.cpu_s;
  }
  result.rejected = result.evaluations - result.legal;
  result.evals_per_s = static_cast<double>(result.evaluations) / elapsed_s;
  result.evals_per_cpu_s = static_cast<double>(result.evaluations) / cpu_s;
  result.legal_fraction = ratio(result.legal, result.evaluations);
  result.ode_query_fraction = ratio(result.ode_queries, result.evaluations);
  return result;
}

// A built-in primitive's table under a generated mesh resting on z = 0.
models::ObjectModel on_table_of(const models::ObjectModel& primitive, const std::string& name,
                                models::TriangleMesh mesh) {
  const models::Aabb bounds = models::bounds(mesh);
  models::transform_mesh(mesh, Pose(Eigen::Translation3d(0, 0, -bounds.min.z())));
  models::ObjectModel object = models::make_object(name, std::move(mesh));
  object.obstacles = primitive.obstacles;
  return object;
}

double median(std::vector<double> values) {
  if (values.empty()) {
    return 0.0;
  }
  std::sort(values.begin(), values.end());
  const std::size_t middle = values.size() / 2;
  return values.size() % 2 == 1 ? values[middle] : 0.5 * (values[middle - 1] + values[middle]);
}

// The ceil(n/2)-th smallest: with censored runs sorted last, a measured
// value whenever at least half the runs are not censored.
double lower_median(std::vector<double> values) {
  if (values.empty()) {
    return 0.0;
  }
  const auto middle = static_cast<std::ptrdiff_t>((values.size() - 1) / 2);
  std::nth_element(values.begin(), values.begin() + middle, values.end());
  return values[static_cast<std::size_t>(middle)];
}

}  // namespace

Pose bench_reference_pose(const models::ObjectModel& object, int direction) {
  const models::Aabb box = models::bounds(object.mesh);
  const Vector3 centre = 0.5 * (box.min + box.max);
  const double radius = 0.5 * (box.max - box.min).norm();
  const double azimuth_rad = direction * std::numbers::pi / 4.0;
  const double elevation_rad = std::numbers::pi / 4.0;
  const Vector3 towards_hand(std::cos(elevation_rad) * std::cos(azimuth_rad),
                             std::cos(elevation_rad) * std::sin(azimuth_rad),
                             std::sin(elevation_rad));
  // Hand +z (the approach) points at the centre; its x stays horizontal.
  const Vector3 z = -towards_hand;
  const Vector3 x = Vector3::UnitZ().cross(z).normalized();
  Matrix3 rotation;
  rotation.col(0) = x;
  rotation.col(1) = z.cross(x);
  rotation.col(2) = z;
  Pose X_ObjectHand = Pose::Identity();
  X_ObjectHand.linear() = rotation;
  const Vector3 palm_point = centre + towards_hand * (radius + 0.12);
  X_ObjectHand.translation() = palm_point - rotation * Vector3(0, 0, 0.0835);
  return X_ObjectHand;
}

std::vector<Stage1BenchObject> stage1_bench_objects() {
  const models::ObjectModel cylinder = models::make_builtin_object("cylinder");
  std::vector<Stage1BenchObject> objects;
  objects.push_back({cylinder, true});
  objects.push_back(
      {on_table_of(cylinder, "sphere_mesh", models::make_sphere(0.05, 64, 32)), true});
  objects.push_back({models::make_builtin_object("mug"), false});
  objects.push_back({models::make_builtin_object("airplane"), false});
  objects.push_back({on_table_of(cylinder, "bowl", models::make_bowl(0.07, 0.008)), false});
  return objects;
}

Stage1Throughput measure_stage1_throughput(const Stage1ThroughputOptions& options) {
  const models::OdeThreadScope ode;
  const models::HandModel hand = models::load_hand("barrett");
  const std::vector<Stage1BenchObject> objects = stage1_bench_objects();
  const models::ObjectModel& primitive = objects[0].object;
  const models::ObjectModel& sphere = objects[1].object;

  Stage1Throughput result;
  result.primitive_triangles = primitive.mesh.triangles.size();
  result.mesh_triangles = sphere.mesh.triangles.size();
  // The figures quoted since issue 3: one approach (direction 0), options.steps.
  Stage1ThroughputOptions one_approach = options;
  one_approach.approaches = 1;
  one_approach.steps_per_approach = options.steps;
  const Stage1MeshThroughput primitive_run = time_mesh(hand, primitive, true, one_approach);
  const Stage1MeshThroughput sphere_run = time_mesh(hand, sphere, true, one_approach);
  result.stage1_evals_per_s = primitive_run.evals_per_s;
  result.stage1_evals_per_s_mesh = sphere_run.evals_per_s;
  result.stage1_evals_per_cpu_s = primitive_run.evals_per_cpu_s;
  result.stage1_evals_per_cpu_s_mesh = sphere_run.evals_per_cpu_s;
  result.legal_fraction = primitive_run.legal_fraction;
  result.ode_query_fraction = primitive_run.ode_query_fraction;

  for (const Stage1BenchObject& entry : objects) {
    result.meshes.push_back(time_mesh(hand, entry.object, entry.convex, options));
  }
  return result;
}

Stage1Convergence measure_stage1_convergence(const Stage1ConvergenceOptions& options) {
  const models::OdeThreadScope ode;
  const models::HandModel hand = models::load_hand("barrett");
  Stage1Convergence result;
  result.max_steps = options.max_steps;
  std::vector<double> steps;
  std::vector<double> times_s;
  std::vector<double> steps_censored;
  std::vector<double> cpu_s_censored;
  for (const models::BuiltinObjectInfo& info : models::builtin_objects()) {
    const models::ObjectModel object = models::make_builtin_object(info.name);
    const models::SignedDistanceField field(object.mesh);
    for (int direction = 0; direction < options.directions; ++direction) {
      HandObjectSearchConfig config;
      config.stage1.seed = options.seed + static_cast<std::uint64_t>(direction);
      HandObjectSearch search(hand, object, field, bench_reference_pose(object, direction), config);
      ++result.runs;
      const auto start = Clock::now();
      const double cpu_start_s = thread_cpu_s();
      bool converged = false;
      for (std::size_t step = 1; step <= options.max_steps && !converged; ++step) {
        search.planner().step();
        const CandidateBuffer& candidates = search.planner().candidates();
        if (candidates.size() > 0 && candidates[0].energy < 0.0) {
          times_s.push_back(std::chrono::duration<double>(Clock::now() - start).count());
          steps.push_back(static_cast<double>(step));
          steps_censored.push_back(static_cast<double>(step));
          ++result.converged;
          converged = true;
        }
      }
      // A run that never got there counts at the step limit, and its time as
      // longer than every run that got there (the CPU time of its max_steps
      // is only a lower bound), so both sort after the converged runs.
      const double cpu_s = thread_cpu_s() - cpu_start_s;
      cpu_s_censored.push_back(converged ? cpu_s : std::numeric_limits<double>::infinity());
      if (!converged) {
        steps_censored.push_back(static_cast<double>(options.max_steps));
      }
    }
  }
  result.median_steps = median(steps);
  result.median_time_s = median(times_s);
  result.median_steps_censored = lower_median(steps_censored);
  result.median_cpu_s_censored = lower_median(cpu_s_censored);
  return result;
}

}  // namespace planner::search
