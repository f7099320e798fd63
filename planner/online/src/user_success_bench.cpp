// User success over random user approaches (see user_success_bench.hpp).
#include "planner/online/user_success_bench.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <memory>
#include <numbers>
#include <random>
#include <thread>

#include "planner/closing/lift_test.hpp"
#include "planner/models/hand_loader.hpp"
#include "planner/models/link_volume_points.hpp"
#include "planner/models/object_set.hpp"
#include "planner/models/ode_thread.hpp"
#include "planner/online/online_grasp_planner.hpp"
#include "planner/online/stage2_bench.hpp"

namespace planner::online {

ContainmentDepth deepest_link_sample_inside(const models::HandModel& hand,
                                            std::span<const Pose> X_ObjectLink,
                                            const models::MeshContainment& containment,
                                            double spacing_m, double stop_above_m) {
  ContainmentDepth result;
  models::for_each_link_volume_point(
      hand, X_ObjectLink, spacing_m,
      [&](const Pose& X_ObjectShape, double radius_m) {
        if (result.depth_m > stop_above_m) {
          return false;
        }
        const Vector3 center = X_ObjectShape.translation();
        return (center.array() + radius_m >= containment.low().array()).all() &&
               (center.array() - radius_m <= containment.high().array()).all();
      },
      [&](int link, const Vector3& p_Object) {
        if (result.depth_m > stop_above_m || !containment.contains(p_Object)) {
          return;
        }
        ++result.samples_inside;
        const double depth_m = containment.distance_to_surface_m(p_Object);
        if (depth_m > result.depth_m) {
          result.depth_m = depth_m;
          result.link = link;
        }
      });
  return result;
}

bool closed_link_poses(const models::HandModel& hand, const TestedGrasp& grasp,
                       std::vector<double>& joints, std::vector<Pose>& X_ObjectLink) {
  const std::size_t n = grasp.solution.dof_count;
  return hand.dofs_to_joints(std::span<const double>(grasp.solution.closed_dofs_rad.data(), n),
                             std::span<const double>(grasp.breakaway_at.data(), n), joints) &&
         hand.forward_kinematics_joints(joints, from_row_major(grasp.solution.X_ObjectHand),
                                        X_ObjectLink);
}

OnlineGraspPlannerConfig user_run_config(const UserSuccessOptions& options, std::size_t run,
                                         bool seeds) {
  OnlineGraspPlannerConfig config;
  config.tester_count =
      options.tester_threads > 0 ? options.tester_threads : default_tester_count();
  config.seed = options.seed * 1000 + run;
  config.hold_check.enabled = options.hold_check;
  if (!seeds) {
    config.search.seed_standoffs_m.clear();
  }
  return config;
}

RandomUserApproach draw_user_approach(const models::ObjectModel& object,
                                      const UserSuccessOptions& options, std::mt19937_64& random) {
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::normal_distribution<double> normal;
  const double degree = std::numbers::pi / 180.0;
  const double azimuth = 2.0 * std::numbers::pi * unit(random);
  const double elevation = options.max_elevation_deg * degree * unit(random);
  RandomUserApproach approach;
  approach.from = Vector3(std::cos(elevation) * std::cos(azimuth),
                          std::cos(elevation) * std::sin(azimuth), std::sin(elevation));
  // Uniform in a ball of the offset radius.
  Vector3 offset(normal(random), normal(random), normal(random));
  offset = offset.normalized() * std::cbrt(unit(random)) * options.aim_offset_fraction *
           object.max_radius_m;
  approach.aim_Object = object.mass.center_of_mass_m + offset;
  approach.roll_rad = options.roll_max_rad * (2.0 * unit(random) - 1.0);
  approach.standoff_m =
      options.standoff_min_m + (options.standoff_max_m - options.standoff_min_m) * unit(random);
  return approach;
}

UserSuccessMode measure_user_success(Executor& executor, const UserSuccessOptions& options,
                                     bool seeds) {
  const models::OdeThreadScope ode;  // lift tests and user_approach() on this thread
  const models::HandModel hand = models::load_hand("barrett");
  const SteadyMonotonicClock clock;
  UserSuccessMode mode;
  mode.seeds = seeds;
  std::vector<double> times_s;
  std::vector<double> joints(hand.joint_count());
  std::vector<Pose> X_ObjectLink(hand.link_count());
  std::size_t object_index = 0;
  for (const std::string& name : objects_or_builtins(options.objects)) {
    const models::ObjectModel object = models::make_builtin_object(name);
    const models::MeshContainment containment(object.mesh);
    std::unique_ptr<closing::LiftTest> lift_test;
    if (options.run_lift_tests) {
      lift_test = std::make_unique<closing::LiftTest>(hand, object, closing::LiftTestConfig{});
    }
    // The same approaches with seeds on and off: one stream per object.
    std::mt19937_64 random(options.seed * 7919 + object_index++);
    UserSuccessObject row;
    row.name = name;
    const auto check = [&](const TestedGrasp& grasp) {
      const double start_s = thread_cpu_s();
      ContainmentDepth depth;
      if (closed_link_poses(hand, grasp, joints, X_ObjectLink)) {
        depth = deepest_link_sample_inside(hand, X_ObjectLink, containment, options.check_spacing_m,
                                           options.max_link_depth_m);
      } else {
        depth.depth_m = std::numeric_limits<double>::infinity();
      }
      mode.check_cpu_s += thread_cpu_s() - start_s;
      ++mode.solutions_checked;
      const bool valid = depth.depth_m <= options.max_link_depth_m;
      mode.solutions_invalid += valid ? 0 : 1;
      mode.deepest_link_depth_m = std::max(mode.deepest_link_depth_m, depth.depth_m);
      return valid;
    };
    for (std::size_t run = 0; run < options.runs_per_object; ++run) {
      const RandomUserApproach drawn = draw_user_approach(object, options, random);
      const UserApproach approach = user_approach(hand, object, drawn.from, drawn.standoff_m,
                                                  drawn.aim_Object, drawn.roll_rad);
      LatestValueBox<HandPoseInput> hand_box;
      LatestValueBox<SolutionSnapshot> snapshot_box;
      OnlineGraspPlanner planner(hand, object, user_run_config(options, run, seeds), clock,
                                 hand_box, snapshot_box, approach.X_ObjectWrist);
      ++row.runs;
      ++mode.runs;
      if (!planner.start(executor)) {
        planner.stop();
        executor.join_all();
        times_s.push_back(options.time_limit_s);
        continue;
      }
      const auto deadline =
          std::chrono::steady_clock::now() + std::chrono::duration<double>(options.time_limit_s);
      while (std::chrono::steady_clock::now() < deadline &&
             planner.pipeline().counters().first_solution_ns < 0) {
        std::this_thread::sleep_for(std::chrono::milliseconds(2));
      }
      planner.stop();
      const PlannerCountersSnapshot counters = planner.pipeline().counters();
      mode.stage2_invalid_posture += counters.stage2_invalid_posture;
      mode.stage2_not_held += counters.stage2_not_held;
      mode.stage2_hold_checks += counters.stage2_hold_checks;
      mode.stage2_closings += counters.stage2_closings;
      const double first_s =
          counters.first_solution_ns < 0
              ? -1.0
              : 1e-9 * static_cast<double>(counters.first_solution_ns - counters.started_ns);
      const bool solved = first_s >= 0.0 && first_s <= options.time_limit_s;
      times_s.push_back(solved ? first_s : options.time_limit_s);
      for (std::size_t i = 0; i < planner.pipeline().solution_count(); ++i) {
        check(planner.pipeline().solution(i));
      }
      if (!solved) {
        continue;
      }
      ++row.solved;
      const TestedGrasp& shown = planner.pipeline().first_shown();
      mode.first_shown_epsilons.push_back(shown.solution.epsilon);
      if (!check(shown)) {
        continue;
      }
      ++row.valid;
      if (!lift_test) {
        continue;
      }
      const std::size_t n = shown.solution.dof_count;
      const closing::LiftTestResult lift =
          lift_test->run(from_row_major(shown.solution.X_ObjectHand),
                         std::span<const double>(shown.solution.closed_dofs_rad.data(), n),
                         std::span<const double>(shown.breakaway_at.data(), n));
      ++mode.lift_tests;
      if (lift.held) {
        ++mode.lift_held;
        ++row.held;
        ++row.successes;
      }
    }
    row.success = wilson_interval(row.successes, row.runs);
    mode.successes += row.successes;
    mode.solved += row.solved;
    mode.objects.push_back(row);
  }
  mode.success = wilson_interval(mode.successes, mode.runs);
  mode.first_shown_times_s = times_s;
  mode.time_to_first_solution_s_median = quantile(times_s, 0.5);
  mode.time_to_first_solution_s_p95 = quantile(times_s, 0.95);
  mode.first_shown_epsilon_median =
      mode.first_shown_epsilons.empty() ? 0.0 : quantile(mode.first_shown_epsilons, 0.5);
  return mode;
}

}  // namespace planner::online
