// Time to the first solution of the threaded on-line planner for every
// object x bench approach direction, as `grasp-tool bench` measures it (one
// line per object, seconds; -1 = none within the limit), so the runs that
// fail can be told from the slow ones. Not a test: a tool for the issue-6
// work. usage: ttfs_diagnostic [time_limit_s] [--plan-poses] [--testers N]
// [--refine ATTEMPTS] [--no-idle-search] [--lift] [--counters] [object...];
// --no-idle-search: testers wait for stage 1 (no search of their own); --lift runs the
// bench's lift tests (held of tested, per object); --refine sets stage 2's
// local refinement attempts (0 = off); --counters adds a line per run: stage-1 steps,
// candidates queued and dropped, closings, no force closure, below the
// epsilon threshold, refinement closings and refined solutions, restarts.
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cstring>

#include "fake_stages.hpp"
#include "planner/online/online_grasp_planner.hpp"
#include "planner/online/stage2_bench.hpp"

int main(int argc, char** argv) {
  planner::online::Stage2BenchOptions options;
  bool print_counters = false;
  options.run_lift_tests = false;
  for (int i = 1; i < argc; ++i) {
    if (std::strcmp(argv[i], "--plan-poses") == 0) {
      options.user_holdable_approaches = false;
    } else if (std::strcmp(argv[i], "--refine") == 0 && i + 1 < argc) {
      options.refinement.attempts = static_cast<std::size_t>(std::atoi(argv[++i]));
    } else if (std::strcmp(argv[i], "--no-idle-search") == 0) {
      options.tester_idle_search = false;
    } else if (std::strcmp(argv[i], "--lift") == 0) {
      options.run_lift_tests = true;
    } else if (std::strcmp(argv[i], "--counters") == 0) {
      print_counters = true;
    } else if (std::strcmp(argv[i], "--testers") == 0 && i + 1 < argc) {
      options.tester_threads = static_cast<std::size_t>(std::atoi(argv[++i]));
    } else if (i == 1 && std::atof(argv[i]) > 0.0) {
      options.time_limit_s = std::atof(argv[i]);
    } else {
      options.objects.emplace_back(argv[i]);
    }
  }
  online_test::ThreadExecutor executor;
  planner::online::Stage2Bench result;
  planner::online::measure_time_to_first_solution(executor, options, result);
  std::size_t run = 0;
  for (const std::string& name : result.object_names) {
    std::printf("%-9s", name.c_str());
    for (std::size_t d = 0; d < planner::online::bench_approach_directions().size(); ++d) {
      std::printf(" %6.3f", result.run_first_solution_s[run++]);
    }
    std::printf("\n");
  }
  if (print_counters) {
    for (std::size_t i = 0; i < result.run_counters.size(); ++i) {
      const planner::online::PlannerCountersSnapshot& c = result.run_counters[i];
      std::printf(
          "run %2zu %6.3f s: steps %llu queued %llu dropped %llu closings %llu no_fc %llu "
          "below %llu refinement_closings %llu refined_accepted %llu restarts %llu busy %.0f%% "
          "idle_steps %llu idle_closings %llu\n",
          i, result.run_first_solution_s[i], static_cast<unsigned long long>(c.stage1_steps),
          static_cast<unsigned long long>(c.candidates_queued),
          static_cast<unsigned long long>(c.candidates_dropped),
          static_cast<unsigned long long>(c.stage2_closings),
          static_cast<unsigned long long>(c.stage2_no_force_closure),
          static_cast<unsigned long long>(c.stage2_below_threshold),
          static_cast<unsigned long long>(c.stage2_refinement_closings),
          static_cast<unsigned long long>(c.stage2_refined_accepted),
          static_cast<unsigned long long>(c.restarts),
          100.0 * 1e-9 * static_cast<double>(c.stage2_busy_ns) /
              (static_cast<double>(options.tester_threads > 0
                                       ? options.tester_threads
                                       : planner::online::default_tester_count()) *
               result.run_wall_s[i]),
          static_cast<unsigned long long>(c.idle_search_steps),
          static_cast<unsigned long long>(c.idle_search_closings));
    }
  }
  if (options.run_lift_tests) {
    for (std::size_t i = 0; i < result.object_names.size(); ++i) {
      std::printf("lift %-9s held %zu of %zu\n", result.object_names[i].c_str(),
                  result.object_lift_held[i], result.object_lift_tests[i]);
    }
    std::printf("lift held %zu of %zu (refined grasps: %zu of %zu)\n", result.lift_held,
                result.lift_tests, result.lift_held_refined, result.lift_tests_refined);
  }
  std::printf("solved %zu of %zu, median %.3f s, p95 %.3f s (unsolved count as %.1f s)\n",
              result.runs_solved, result.runs, result.time_to_first_solution_s_median,
              result.time_to_first_solution_s_p95, options.time_limit_s);
  return 0;
}
