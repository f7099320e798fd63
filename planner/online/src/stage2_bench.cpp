// Stage-2 and whole-system measurements (see stage2_bench.hpp).
#include "planner/online/stage2_bench.hpp"

#include <time.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <memory>
#include <numbers>
#include <span>
#include <thread>

#include "planner/closing/clearance_field.hpp"
#include "planner/closing/grasp_check.hpp"
#include "planner/closing/lift_test.hpp"
#include "planner/closing/link_surface_samples.hpp"
#include "planner/models/collision_world.hpp"
#include "planner/models/hand_loader.hpp"
#include "planner/models/object_set.hpp"
#include "planner/models/ode_thread.hpp"
#include "planner/models/signed_distance_field.hpp"
#include "planner/online/bench_support.hpp"
#include "planner/online/online_grasp_planner.hpp"
#include "planner/quality/friction_table.hpp"
#include "planner/search/approach_space.hpp"
#include "planner/search/hand_object_search.hpp"
#include "planner/search/posed_hand.hpp"

namespace planner::online {

namespace {

using SteadyClock = std::chrono::steady_clock;

constexpr quality::Material kMaterials[] = {quality::Material::glass,   quality::Material::metal,
                                            quality::Material::plastic, quality::Material::wood,
                                            quality::Material::rubber,  quality::Material::stone};

}  // namespace

Pose wrist_pose_towards(const models::HandModel& hand, const Vector3& center_Object,
                        const Vector3& from, double distance_m, double roll_rad) {
  const Matrix3 R_HandApproach = hand.X_HandApproach().linear();
  const Vector3 approach_Object = -from.normalized();
  Vector3 up = Vector3::UnitZ();
  if (std::abs(up.dot(approach_Object)) > 0.95) {
    up = Vector3::UnitX();
  }
  Matrix3 R_ObjectApproach;
  R_ObjectApproach.col(2) = approach_Object;
  R_ObjectApproach.col(0) = (up - up.dot(approach_Object) * approach_Object).normalized();
  R_ObjectApproach.col(1) = R_ObjectApproach.col(2).cross(R_ObjectApproach.col(0));
  R_ObjectApproach =
      R_ObjectApproach * Eigen::AngleAxisd(roll_rad, Vector3::UnitZ()).toRotationMatrix();
  Pose X_ObjectHand = Pose::Identity();
  X_ObjectHand.linear() = R_ObjectApproach * R_HandApproach.transpose();
  X_ObjectHand.translation() = center_Object + distance_m * from.normalized();
  return X_ObjectHand;
}

UserApproach user_approach(const models::HandModel& hand, const models::ObjectModel& object,
                           const Vector3& from, double standoff_m) {
  return user_approach(hand, object, from, standoff_m, object.mass.center_of_mass_m, 0.0);
}

UserApproach user_approach(const models::HandModel& hand, const models::ObjectModel& object,
                           const Vector3& from, double standoff_m, const Vector3& aim_Object,
                           double roll_rad) {
  const search::ApproachSpace space(
      search::approach_space_for(hand, search::ApproachSpaceConfig{}));
  const search::SearchState start = space.default_state();
  search::PosedHand posed(hand);
  models::CollisionWorld world(hand, object,
                               {.max_contacts_per_pair = 1, .check_self_collision = false});
  // One contact per palm shape and body at most (one per pair asked), so
  // object contacts can never crowd out an obstacle contact.
  std::vector<models::CollisionContact> contacts(
      std::max<std::size_t>(
          1, hand.links()[static_cast<std::size_t>(hand.palm_link())].shapes.size()) *
      (1 + object.obstacles.size()));
  // The palm only: the fingers' shape is the planner's to choose.
  const models::LinkMask palm = models::LinkMask{1} << hand.palm_link();
  std::uint64_t placement_id = 0;
  enum class Touch { nothing, the_object, an_obstacle };
  const auto palm_touch = [&](const Pose& X_ObjectWrist) {
    posed.place({++placement_id, start, space.amplitudes(start), X_ObjectWrist});
    const std::size_t count = world.contacts(posed.X_ObjectLink(), palm, contacts);
    const auto touched = std::span<const models::CollisionContact>(contacts.data(), count);
    if (std::any_of(touched.begin(), touched.end(), [](const models::CollisionContact& c) {
          return c.other == models::CollisionContact::Other::obstacle;
        })) {
      return Touch::an_obstacle;
    }
    return touched.empty() ? Touch::nothing : Touch::the_object;
  };
  const Vector3 center = aim_Object;
  // Far enough out that the palm starts clear of the object from any side.
  const double far_m = object.max_radius_m + 0.30;
  constexpr double kSlideStep_m = 0.002;
  // Slides the palm in from far_m towards the centre: the wrist's distance
  // from the centre where it first touches the object, or a negative value
  // when it touches an obstacle first (or never touches the object).
  const auto first_object_touch_m = [&](const Vector3& direction) {
    for (double distance_m = far_m; distance_m > 0.0; distance_m -= kSlideStep_m) {
      switch (palm_touch(wrist_pose_towards(hand, center, direction, distance_m, roll_rad))) {
        case Touch::an_obstacle:
          return -1.0;
        case Touch::the_object:
          return distance_m;
        case Touch::nothing:
          break;
      }
    }
    return -1.0;
  };
  const Vector3 direction = from.normalized();
  const double degree = std::numbers::pi / 180.0;
  const double azimuth = std::atan2(direction.y(), direction.x());
  const double start_elevation_deg = std::asin(std::clamp(direction.z(), -1.0, 1.0)) / degree;
  UserApproach approach;
  approach.X_ObjectWrist =
      wrist_pose_towards(hand, center, direction, approach.distance_m, roll_rad);
  approach.elevation_deg = start_elevation_deg;
  for (int step = 0; start_elevation_deg + 5.0 * (step - 1) < 90.0; ++step) {
    const double elevation_deg = std::min(start_elevation_deg + 5.0 * step, 90.0);
    const double elevation = elevation_deg * degree;
    const Vector3 raised =
        step == 0 ? direction
                  : Vector3(std::cos(elevation) * std::cos(azimuth),
                            std::cos(elevation) * std::sin(azimuth), std::sin(elevation));
    const double touch_m = first_object_touch_m(raised);
    if (touch_m > 0.0) {
      // Backed off along the same clear path, so the start is clear too.
      approach.distance_m = touch_m + standoff_m;
      approach.X_ObjectWrist =
          wrist_pose_towards(hand, center, raised, approach.distance_m, roll_rad);
      approach.elevation_deg = elevation_deg;
      approach.raised = step > 0;
      approach.clear = true;
      return approach;
    }
  }
  return approach;
}

std::vector<Vector3> bench_approach_directions() {
  std::vector<Vector3> directions;
  const double degree = std::numbers::pi / 180.0;
  for (double azimuth_deg : {0.0, 90.0, 180.0, 270.0}) {
    directions.emplace_back(std::cos(azimuth_deg * degree), std::sin(azimuth_deg * degree), 0.0);
  }
  const double elevation = 45.0 * degree;
  for (double azimuth_deg : {45.0, 165.0, 285.0}) {
    directions.emplace_back(std::cos(elevation) * std::cos(azimuth_deg * degree),
                            std::cos(elevation) * std::sin(azimuth_deg * degree),
                            std::sin(elevation));
  }
  directions.emplace_back(0.0, 0.0, 1.0);
  return directions;
}

std::vector<PreGrasp> collect_pregrasps(const models::HandModel& hand,
                                        const models::ObjectModel& object,
                                        const models::SignedDistanceField& field,
                                        const Stage2BenchOptions& options) {
  const std::vector<Vector3> directions = bench_approach_directions();
  std::vector<std::vector<PreGrasp>> per_direction(directions.size());
  for (std::size_t d = 0; d < directions.size(); ++d) {
    search::HandObjectSearchConfig config;
    config.stage1.seed = options.seed + d;
    config.energy.space = options.stage1_energy_space;
    search::HandObjectSearch search(
        hand, object, field, wrist_pose_towards(hand, object.mass.center_of_mass_m, directions[d]),
        config);
    search.planner().step(options.stage1_steps_per_direction);
    for (const search::Candidate& found : search.planner().candidates().candidates()) {
      PreGrasp pregrasp;
      pregrasp.X_ObjectHand = found.X_ObjectHand;
      pregrasp.dofs_rad.assign(hand.dof_count(), 0.0);
      if (search::amplitudes_to_dofs(hand, found.amplitudes(), pregrasp.dofs_rad)) {
        per_direction[d].push_back(std::move(pregrasp));
      }
    }
  }
  std::vector<PreGrasp> pregrasps;
  for (std::size_t rank = 0; pregrasps.size() < options.candidates_per_object; ++rank) {
    bool any = false;
    for (const std::vector<PreGrasp>& list : per_direction) {
      if (rank < list.size() && pregrasps.size() < options.candidates_per_object) {
        pregrasps.push_back(list[rank]);
        any = true;
      }
    }
    if (!any) {
      break;
    }
  }
  return pregrasps;
}

EnergySpaceEffect measure_energy_space_effect(const Stage2BenchOptions& options,
                                              search::PotentialQualitySpace space) {
  const models::OdeThreadScope ode;
  const models::HandModel hand = models::load_hand("barrett");
  Stage2BenchOptions collect_options = options;
  collect_options.stage1_energy_space = space;
  EnergySpaceEffect effect;
  effect.space = space == search::PotentialQualitySpace::wrench_6d ? "wrench_6d" : "force_3d";
  const closing::GraspCheckConfig check_config;
  for (const std::string& name : objects_or_builtins(options.objects)) {
    const models::ObjectModel object = models::make_builtin_object(name);
    const models::SignedDistanceField field(object.mesh);
    const closing::ClearanceField clearance(object, field);
    const closing::LinkSurfaceSamples samples(hand, check_config.closing.sample_spacing_m);
    const double cpu_start_s = thread_cpu_s();
    const std::vector<PreGrasp> pregrasps = collect_pregrasps(hand, object, field, collect_options);
    effect.stage1_cpu_s += thread_cpu_s() - cpu_start_s;
    effect.stage1_steps += bench_approach_directions().size() * options.stage1_steps_per_direction;
    ++effect.objects;
    effect.candidates += pregrasps.size();
    closing::GraspCheck check(hand, object, clearance, samples, check_config, nullptr);
    for (const PreGrasp& pregrasp : pregrasps) {
      const closing::GraspCheckResult& checked =
          check.check(pregrasp.X_ObjectHand, pregrasp.dofs_rad);
      if (check.closing().status == closing::ClosingStatus::converged) {
        ++effect.closings;
        effect.force_closure += checked.force_closure ? 1 : 0;
        effect.accepted += checked.accepted ? 1 : 0;
      }
    }
  }
  const auto closings = static_cast<double>(effect.closings);
  effect.force_closure_rate =
      effect.closings > 0 ? static_cast<double>(effect.force_closure) / closings : 0.0;
  effect.accepted_rate =
      effect.closings > 0 ? static_cast<double>(effect.accepted) / closings : 0.0;
  effect.stage1_cpu_s_per_candidate =
      effect.candidates > 0 ? effect.stage1_cpu_s / static_cast<double>(effect.candidates) : 0.0;
  return effect;
}

EnergySpaceComparison measure_energy_space_effects(const Stage2BenchOptions& options) {
  return {measure_energy_space_effect(options, search::PotentialQualitySpace::force_3d),
          measure_energy_space_effect(options, search::PotentialQualitySpace::wrench_6d)};
}

Stage2Bench measure_stage2_closings(const Stage2BenchOptions& options) {
  const models::OdeThreadScope ode;
  const models::HandModel hand = models::load_hand("barrett");
  const auto palm_material = quality::parse_material(hand.description().palm_material)
                                 .value_or(quality::Material::plastic);
  const auto tip_material = quality::parse_material(hand.description().fingertip_material)
                                .value_or(quality::Material::rubber);
  Stage2Bench result;
  for (quality::Material material : kMaterials) {
    MaterialForceClosureRate rate;
    rate.material = std::string(quality::to_string(material));
    rate.fingertip_friction = quality::friction_coefficient(tip_material, material).value_or(0.0);
    rate.palm_friction = quality::friction_coefficient(palm_material, material).value_or(0.0);
    result.force_closure_by_material.push_back(rate);
  }
  double timed_cpu_s = 0.0;
  double timed_wall_s = 0.0;
  const closing::GraspCheckConfig default_check;
  for (const std::string& name : objects_or_builtins(options.objects)) {
    const models::ObjectModel object = models::make_builtin_object(name);
    const models::SignedDistanceField field(object.mesh);
    const closing::ClearanceField clearance(object, field);
    const closing::LinkSurfaceSamples samples(hand, default_check.closing.sample_spacing_m);
    const std::vector<PreGrasp> pregrasps = collect_pregrasps(hand, object, field, options);
    for (std::size_t m = 0; m < std::size(kMaterials); ++m) {
      closing::GraspCheckConfig check_config = default_check;
      check_config.contacts.object_material = kMaterials[m];
      // A pair the friction table has no value for cannot be modelled: skip.
      std::unique_ptr<closing::GraspCheck> check;
      try {
        check = std::make_unique<closing::GraspCheck>(hand, object, clearance, samples,
                                                      check_config, nullptr);
      } catch (const std::invalid_argument&) {
        continue;
      }
      const bool timed = kMaterials[m] == default_check.contacts.object_material;
      const double cpu_start_s = thread_cpu_s();
      const auto wall_start = SteadyClock::now();
      MaterialForceClosureRate& rate = result.force_closure_by_material[m];
      for (const PreGrasp& pregrasp : pregrasps) {
        const closing::GraspCheckResult& checked =
            check->check(pregrasp.X_ObjectHand, pregrasp.dofs_rad);
        if (check->closing().status == closing::ClosingStatus::converged) {
          ++rate.closings;
          rate.force_closure += checked.force_closure ? 1 : 0;
          rate.accepted += checked.accepted ? 1 : 0;
        }
      }
      if (timed) {
        timed_cpu_s += thread_cpu_s() - cpu_start_s;
        timed_wall_s += std::chrono::duration<double>(SteadyClock::now() - wall_start).count();
        result.stage2_closings_timed += pregrasps.size();
      }
    }
  }
  for (MaterialForceClosureRate& rate : result.force_closure_by_material) {
    rate.force_closure_rate = rate.closings > 0 ? static_cast<double>(rate.force_closure) /
                                                      static_cast<double>(rate.closings)
                                                : 0.0;
  }
  const auto timed = static_cast<double>(result.stage2_closings_timed);
  result.stage2_closings_per_s = timed_cpu_s > 0.0 ? timed / timed_cpu_s : 0.0;
  result.stage2_closings_per_wall_s = timed_wall_s > 0.0 ? timed / timed_wall_s : 0.0;
  return result;
}

void measure_time_to_first_solution(Executor& executor, const Stage2BenchOptions& options,
                                    Stage2Bench& result) {
  const models::HandModel hand = models::load_hand("barrett");
  const SteadyMonotonicClock clock;
  // Lift tests and user_approach() use ODE on this thread.
  std::unique_ptr<models::OdeThreadScope> ode;
  if (options.run_lift_tests || options.user_holdable_approaches) {
    ode = std::make_unique<models::OdeThreadScope>();
  }
  std::vector<double> times_s;
  std::vector<double> elevations_deg;
  std::vector<double> distances_m;
  double lift_cpu_s = 0.0;
  double busy_ns = 0.0;
  double tester_ns = 0.0;
  for (const std::string& name : objects_or_builtins(options.objects)) {
    const models::ObjectModel object = models::make_builtin_object(name);
    std::unique_ptr<closing::LiftTest> lift_test;
    if (options.run_lift_tests) {
      lift_test = std::make_unique<closing::LiftTest>(hand, object, closing::LiftTestConfig{});
    }
    std::size_t solved = 0;
    const std::size_t lift_tests_before = result.lift_tests;
    const std::size_t lift_held_before = result.lift_held;
    const std::vector<Vector3> directions = bench_approach_directions();
    for (std::size_t d = 0; d < directions.size(); ++d) {
      LatestValueBox<HandPoseInput> hand_box;
      LatestValueBox<SolutionSnapshot> snapshot_box;
      OnlineGraspPlannerConfig config;
      config.tester_count =
          options.tester_threads > 0 ? options.tester_threads : default_tester_count();
      config.seed = options.seed + d;
      config.refinement = options.refinement;
      config.tester_idle_search = options.tester_idle_search;
      UserApproach approach;
      if (options.user_holdable_approaches) {
        approach = user_approach(hand, object, directions[d]);
        result.approaches_raised += approach.raised ? 1 : 0;
        result.approaches_not_clear += approach.clear ? 0 : 1;
      } else {
        approach.X_ObjectWrist =
            wrist_pose_towards(hand, object.mass.center_of_mass_m, directions[d]);
        approach.elevation_deg = std::asin(std::clamp(directions[d].normalized().z(), -1.0, 1.0)) *
                                 180.0 / std::numbers::pi;
      }
      elevations_deg.push_back(approach.elevation_deg);
      distances_m.push_back(approach.distance_m);
      OnlineGraspPlanner planner(hand, object, config, clock, hand_box, snapshot_box,
                                 approach.X_ObjectWrist);
      if (!planner.start(executor)) {
        planner.stop();
        executor.join_all();
        continue;
      }
      // Polled every 2 ms; the planner stamps the first solution itself.
      const auto deadline =
          SteadyClock::now() + std::chrono::duration<double>(options.time_limit_s);
      while (SteadyClock::now() < deadline && planner.pipeline().counters().first_solution_ns < 0) {
        std::this_thread::sleep_for(std::chrono::milliseconds(2));
      }
      planner.stop();  // joins the threads
      const std::int64_t stopped_ns = clock.now_ns();
      const PlannerCountersSnapshot counters = planner.pipeline().counters();
      result.run_counters.push_back(counters);
      ++result.runs;
      result.stage2_closings += counters.stage2_closings;
      result.stage2_accepted += counters.stage2_accepted;
      result.stage2_invalid_start += counters.stage2_invalid_start;
      result.stage2_no_force_closure += counters.stage2_no_force_closure;
      result.stage2_below_threshold += counters.stage2_below_threshold;
      result.stage2_invalid_posture += counters.stage2_invalid_posture;
      result.stage2_refinement_closings += counters.stage2_refinement_closings;
      result.stage2_refined_accepted += counters.stage2_refined_accepted;
      result.stage2_capped += counters.stage2_capped;
      result.idle_search_closings += counters.idle_search_closings;
      busy_ns += static_cast<double>(counters.stage2_busy_ns);
      // Testing goes on until stop() has joined, so the busy share is of
      // the whole run, start to stop.
      const double run_ns = static_cast<double>(stopped_ns - counters.started_ns);
      tester_ns += static_cast<double>(config.tester_count) * run_ns;
      result.run_wall_s.push_back(1e-9 * run_ns);
      result.stage1_restarts += counters.restarts;
      if (counters.first_solution_ns < 0) {
        times_s.push_back(options.time_limit_s);
        result.run_first_solution_s.push_back(-1.0);
        continue;
      }
      ++solved;
      times_s.push_back(1e-9 *
                        static_cast<double>(counters.first_solution_ns - counters.started_ns));
      result.run_first_solution_s.push_back(times_s.back());
      const std::size_t lifts =
          lift_test ? std::min(options.lift_tests_per_run, planner.pipeline().solution_count()) : 0;
      for (std::size_t rank = 0; rank < lifts; ++rank) {
        const TestedGrasp& grasp = planner.pipeline().solution(rank);
        const std::size_t dofs = grasp.solution.dof_count;
        const double lift_start_s = thread_cpu_s();
        const closing::LiftTestResult lift =
            lift_test->run(from_row_major(grasp.solution.X_ObjectHand),
                           std::span<const double>(grasp.solution.closed_dofs_rad.data(), dofs),
                           std::span<const double>(grasp.breakaway_at.data(), dofs));
        lift_cpu_s += thread_cpu_s() - lift_start_s;
        ++result.lift_tests;
        result.lift_held += lift.held ? 1 : 0;
        result.lift_tests_refined += grasp.refined ? 1 : 0;
        result.lift_held_refined += grasp.refined && lift.held ? 1 : 0;
      }
    }
    result.runs_solved += solved;
    result.object_names.push_back(name);
    result.object_runs_solved.push_back(solved);
    result.object_lift_tests.push_back(result.lift_tests - lift_tests_before);
    result.object_lift_held.push_back(result.lift_held - lift_held_before);
  }
  result.time_to_first_solution_s_median = quantile(times_s, 0.5);
  result.time_to_first_solution_s_p95 = quantile(times_s, 0.95);
  result.tester_busy_fraction = tester_ns > 0.0 ? busy_ns / tester_ns : 0.0;
  result.approach_elevation_deg_median = quantile(elevations_deg, 0.5);
  result.approach_distance_m_median = quantile(distances_m, 0.5);
  result.lift_cpu_s_per_test =
      result.lift_tests > 0 ? lift_cpu_s / static_cast<double>(result.lift_tests) : 0.0;
  result.lift_success_rate = result.lift_tests > 0 ? static_cast<double>(result.lift_held) /
                                                         static_cast<double>(result.lift_tests)
                                                   : 0.0;
}

}  // namespace planner::online
