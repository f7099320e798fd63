// Not a test: every closing verdict of a fixed candidate set, one line per
// candidate, and the closings per CPU second over it, so two builds of the
// closer can be compared verdict by verdict (issue 19: a faster closer must
// give the same accepted/rejected verdicts, or explain the differences).
// The set: the bench's stage-1 candidates (collect_pregrasps, bench seeds)
// for every built-in object, Barrett hand, default material.
// usage: closing_verdicts [SEEDS (4) [MIN_STEP_M]] > verdicts.txt
// (SEEDS stage-1 seeds per object; the rest override the ClosingConfig defaults)
// Line: object seed index status steps palm fc accepted epsilon dofs...
// Compare two files with tests/closing/compare_verdicts.py.
#include <cstdio>
#include <cstdlib>
#include <string>

#include "planner/closing/clearance_field.hpp"
#include "planner/closing/grasp_check.hpp"
#include "planner/closing/link_surface_samples.hpp"
#include "planner/models/hand_loader.hpp"
#include "planner/models/object_set.hpp"
#include "planner/models/ode_thread.hpp"
#include "planner/models/signed_distance_field.hpp"
#include "planner/online/bench_support.hpp"
#include "planner/online/stage2_bench.hpp"

int main(int argc, char** argv) {
  using namespace planner;
  const long seeds = argc > 1 ? std::strtol(argv[1], nullptr, 10) : 4;
  if (seeds <= 0) {
    std::fprintf(stderr, "usage: closing_verdicts [SEEDS]\n");
    return 2;
  }
  const models::OdeThreadScope ode;
  const models::HandModel hand = models::load_hand("barrett");
  online::Stage2BenchOptions options;
  closing::GraspCheckConfig config;
  if (argc > 2) {
    config.closing.min_step_motion_m = std::strtod(argv[2], nullptr);
  }
  double cpu_s = 0.0;
  std::size_t closings = 0;
  std::size_t steps = 0;
  std::size_t approach_steps = 0;
  for (const models::BuiltinObjectInfo& info : models::builtin_objects()) {
    const std::string& name = info.name;
    const models::ObjectModel object = models::make_builtin_object(name);
    const models::SignedDistanceField field(object.mesh);
    const closing::ClearanceField clearance(object, field);
    const closing::LinkSurfaceSamples samples(hand, config.closing.sample_spacing_m);
    closing::GraspCheck check(hand, object, clearance, samples, config, nullptr);
    for (long seed = 0; seed < seeds; ++seed) {
      options.seed = 1 + 100 * static_cast<std::uint64_t>(seed);
      const std::vector<online::PreGrasp> pregrasps =
          online::collect_pregrasps(hand, object, field, options);
      for (std::size_t i = 0; i < pregrasps.size(); ++i) {
        const double start_s = online::thread_cpu_s();
        const closing::GraspCheckResult& result =
            check.check(pregrasps[i].X_ObjectHand, pregrasps[i].dofs_rad);
        cpu_s += online::thread_cpu_s() - start_s;
        ++closings;
        const closing::ClosingResult& closed = check.closing();
        steps += closed.steps;
        approach_steps += closed.approach_steps;
        std::printf("%s %ld %zu %d %zu %d %d %d %.6f", name.c_str(), seed, i,
                    static_cast<int>(closed.status), closed.steps, closed.palm_touched ? 1 : 0,
                    result.force_closure ? 1 : 0, result.accepted ? 1 : 0, result.quality.epsilon);
        for (std::uint32_t d = 0; d < closed.dof_count; ++d) {
          std::printf(" %.6f", closed.dofs[d]);
        }
        std::printf("\n");
      }
    }
  }
  std::fprintf(stderr,
               "closings %zu, cpu %.3f s, %.1f closings per CPU s, %.1f steps per closing "
               "(%.1f in the approach)\n",
               closings, cpu_s, static_cast<double>(closings) / cpu_s,
               static_cast<double>(steps) / static_cast<double>(closings),
               static_cast<double>(approach_steps) / static_cast<double>(closings));
  return 0;
}
