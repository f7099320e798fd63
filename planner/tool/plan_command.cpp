// grasp-tool plan: runs the on-line planner for a hand and an object with the
// wrist held 15 cm from the object's centre along --approach-from, pointing
// at it, for --time-limit seconds (threads) or a fixed amount of work
// (--deterministic / --work: one thread, same output bytes for a seed), and
// prints the solutions as JSON: per solution the closed DOFs, every URDF
// joint's value after breakaway, each DOF's breakaway state and the link
// poses, so an outside tool can rebuild the posture.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <span>
#include <stdexcept>
#include <string>
#include <string_view>
#include <thread>

#include "cli/command_line.hpp"
#include "cli/validators.hpp"
#include "plan_report.hpp"
#include "planner/closing/lift_test.hpp"
#include "planner/core/direction_text.hpp"
#include "planner/models/convex_hull.hpp"
#include "planner/models/hand_loader.hpp"
#include "planner/models/object_set.hpp"
#include "planner/models/ode_thread.hpp"
#include "planner/online/bench_support.hpp"
#include "planner/online/online_grasp_planner.hpp"
#include "planner/online/std_thread_executor.hpp"

namespace {

using planner::Pose;
using planner::Vector3;

constexpr double kWristDistance_m = 0.15;
// Deterministic work per slice: handsim's lockstep work (scenario.hpp's
// planner defaults), one slice per 0.2 s of simulated time.
constexpr std::size_t kSliceStage1Steps = 2000;
constexpr std::size_t kSliceTests = 6;
constexpr double kSlice_s = 0.2;
constexpr std::size_t kDefaultWorkSlices = 10;

// Deterministic mode's clock: time moves only between slices, so no closing
// hits its time budget and every figure depends on the seed alone.
class SliceClock final : public planner::MonotonicClock {
 public:
  std::int64_t now_ns() const noexcept override { return now_ns_; }
  void advance_ns(std::int64_t ns) noexcept { now_ns_ += ns; }

 private:
  std::int64_t now_ns_ = 0;
};

struct PlanOptions {
  std::string hand;
  std::string object;
  double object_scale = 1.0;
  Vector3 approach_from = Vector3::UnitX();
  double time_limit_s = 2.0;
  std::uint64_t seed = 1;
  std::size_t threads = planner::online::default_tester_count();
  bool lift_test = false;
  bool json = false;
  std::string html_path;  // the HTML report (plan_report.hpp); empty: none
  // > 0: deterministic, this many slices of fixed work instead of the time
  // limit.
  std::size_t work_slices = 0;
  double density_kg_per_m3 = 0.0;  // > 0: replaces the object's density
};

// The hands and built-in objects, for the help.
std::string models_text() {
  std::string text = "hands:";
  for (const std::string& name : planner::models::builtin_hand_names()) {
    text += " " + name;
  }
  text += "\nbuilt-in objects:";
  for (const auto& info : planner::models::builtin_objects()) {
    std::string name = info.name;
    name.resize(std::max<std::size_t>(name.size(), 10), ' ');
    text += "\n  " + name + " " + info.description;
  }
  return text;
}

CLI::Validator positive(std::string what) {
  return cli::number(std::move(what), [](double value) { return value > 0.0; });
}

void add_work_options(CLI::App& app, PlanOptions& options, bool& deterministic) {
  CLI::Option* time_limit =
      app.add_option("--time-limit", options.time_limit_s,
                     "plan for this long on the planner's\n"
                     "threads (default 2; not with\n"
                     "--deterministic or --work)")
          ->type_name("SECONDS")
          ->check(cli::number("a number of seconds in (0, 3600]",
                              [](double value) { return value > 0.0 && value <= 3600.0; }));
  app.add_option("--seed", options.seed, "the planner's seed (default 1)")
      ->type_name("N")
      ->transform(cli::whole_number());
  app.add_option("--threads", options.threads,
                 "stage-2 tester threads (default: all cores\nbut one)")
      ->type_name("N")
      ->transform(cli::whole_number(1, 64));
  CLI::Option* fixed = app.add_flag("--deterministic", deterministic,
                                    "fixed work instead of --time-limit, on this\n"
                                    "thread: 10 slices (--work SLICES) of 2000\n"
                                    "stage-1 steps and 6 closings each, time\n"
                                    "counted as 0.2 s per slice (a slice's\n"
                                    "solutions at its end); the output is the\n"
                                    "same bytes for the same arguments");
  CLI::Option* work =
      app.add_option("--work", options.work_slices, "deterministic, this many slices")
          ->type_name("SLICES")
          ->transform(cli::whole_number(1, 100000));
  time_limit->excludes(fixed)->excludes(work);
}

// nullopt: parsed; else the exit code.
std::optional<int> parse_options(std::span<const std::string_view> arguments,
                                 PlanOptions& options) {
  cli::CommandLine command_line(
      "grasp-tool plan",
      "Runs the on-line planner with the wrist 15 cm from the object's centre along\n"
      "--approach-from (object frame), pointing at it, and prints the solutions.");
  CLI::App& app = command_line.app();
  app.footer(models_text);  // made only for --help
  app.add_option("--hand", options.hand, "a built-in hand or a .yaml/.urdf path")
      ->required()
      ->type_name("NAME");
  app.add_option("--object", options.object, "a built-in object or a mesh file")
      ->required()
      ->type_name("PATH_OR_BUILTIN");
  app.add_option("--object-scale", options.object_scale, "scales the object (default 1)")
      ->type_name("S")
      ->check(positive("a number > 0"));
  app.add_option_function<std::string>(
         "--approach-from",
         [&options](const std::string& text) {
           options.approach_from = *planner::parse_direction_text(text.c_str());
         },
         "where the wrist comes from (default 1,0,0)")
      ->type_name("x,y,z")
      ->check(cli::text_check("x,y,z (non-zero)", [](const std::string& text) {
        return planner::parse_direction_text(text.c_str()).has_value();
      }));
  bool deterministic = false;
  add_work_options(app, options, deterministic);
  app.add_flag("--lift-test", options.lift_test, "lift-test every solution after planning");
  app.add_option("--density", options.density_kg_per_m3,
                 "the object's density for the lift test\n(mass = density x volume)")
      ->type_name("KG_PER_M3")
      ->check(positive("a density > 0 kg/m^3"));
  app.add_flag("--json", options.json, "the whole report as JSON (else one line)");
  app.add_option("--html", options.html_path,
                 "also an HTML report: the solutions in 3-D\nwith their contacts, ranked")
      ->type_name("FILE.html");
  if (const std::optional<int> exit_code = command_line.parse(arguments)) {
    return exit_code;
  }
  if (deterministic && options.work_slices == 0) {
    options.work_slices = kDefaultWorkSlices;
  }
  return std::nullopt;
}

// The wrist kWristDistance_m from the centre along `from`, its approach axis
// pointing at the centre; the hand's x axis as close to object +z as possible.
Pose wrist_pose(const planner::models::HandModel& hand, const Vector3& center_Object,
                const Vector3& from) {
  const planner::Matrix3 R_HandApproach = hand.X_HandApproach().linear();
  const Vector3 approach_Object = -from;
  Vector3 up = Vector3::UnitZ();
  if (std::abs(up.dot(approach_Object)) > 0.95) {
    up = Vector3::UnitX();
  }
  planner::Matrix3 R_ObjectApproach;
  R_ObjectApproach.col(2) = approach_Object;
  R_ObjectApproach.col(0) = (up - up.dot(approach_Object) * approach_Object).normalized();
  R_ObjectApproach.col(1) = R_ObjectApproach.col(2).cross(R_ObjectApproach.col(0));
  Pose X_ObjectHand = Pose::Identity();
  X_ObjectHand.linear() = R_ObjectApproach * R_HandApproach.transpose();
  X_ObjectHand.translation() = center_Object + kWristDistance_m * from;
  return X_ObjectHand;
}

// The posture after breakaway: every URDF joint's value by name, each DOF's
// breakaway state and every link's pose in the object frame (row-major).
void add_posture(const planner::models::HandModel& hand, const planner::online::TestedGrasp& grasp,
                 nlohmann::json& solution) {
  const std::size_t dofs = grasp.solution.dof_count;
  const std::span<const double> closed(grasp.solution.closed_dofs_rad.data(), dofs);
  const std::span<const double> breakaway_at(grasp.breakaway_at.data(), dofs);
  std::vector<double> joints(hand.joint_count());
  std::vector<Pose> X_ObjectLink(hand.link_count());
  const Pose X_ObjectHand = planner::from_row_major(grasp.solution.X_ObjectHand);
  if (!hand.dofs_to_joints(closed, breakaway_at, joints) ||
      !hand.forward_kinematics_joints(joints, X_ObjectHand, X_ObjectLink)) {
    throw std::runtime_error("solution's DOFs do not fit the hand model");
  }
  nlohmann::json joint_values = nlohmann::json::object();
  for (std::size_t j = 0; j < hand.joint_count(); ++j) {
    joint_values[hand.joints()[j].name] = joints[j];
  }
  solution["joints_rad"] = joint_values;
  nlohmann::json dof_states = nlohmann::json::object();
  for (std::size_t d = 0; d < dofs; ++d) {
    const planner::models::Dof& dof = hand.dofs()[d];
    const bool breakaway = dof.type == planner::models::Dof::Type::breakaway;
    const bool broken = breakaway && std::isfinite(breakaway_at[d]);
    dof_states[dof.name] = {
        {"type", breakaway ? "breakaway" : "rigid"},
        {"value_rad", closed[d]},
        {"broken_away", broken},
        {"breakaway_at_rad", broken ? nlohmann::json(breakaway_at[d]) : nlohmann::json(nullptr)}};
  }
  solution["dof_states"] = dof_states;
  nlohmann::json links = nlohmann::json::object();
  for (std::size_t l = 0; l < hand.link_count(); ++l) {
    links[hand.links()[l].name] = planner::to_row_major(X_ObjectLink[l]);
  }
  solution["X_ObjectLink"] = links;
}

nlohmann::json solution_json(const planner::models::HandModel& hand,
                             const planner::online::TestedGrasp& grasp,
                             const planner::closing::LiftTestResult* lift) {
  nlohmann::json solution;
  solution["epsilon"] = grasp.solution.epsilon;
  solution["volume"] = std::isfinite(grasp.solution.volume) ? nlohmann::json(grasp.solution.volume)
                                                            : nlohmann::json(nullptr);
  solution["dofs"] =
      std::vector<double>(grasp.solution.closed_dofs_rad.begin(),
                          grasp.solution.closed_dofs_rad.begin() + grasp.solution.dof_count);
  solution["pregrasp_dofs"] =
      std::vector<double>(grasp.solution.pregrasp_dofs_rad.begin(),
                          grasp.solution.pregrasp_dofs_rad.begin() + grasp.solution.dof_count);
  solution["X_ObjectHand"] = grasp.solution.X_ObjectHand;
  add_posture(hand, grasp, solution);
  nlohmann::json contacts = nlohmann::json::array();
  for (std::uint32_t i = 0; i < grasp.contact_count; ++i) {
    const auto& contact = grasp.contacts[i];
    contacts.push_back({{"position_m", contact.position_m},
                        {"normal", contact.normal},
                        {"link", contact.link_index},
                        {"penetration_m", contact.penetration_m},
                        {"friction", contact.friction_coefficient},
                        {"soft", contact.soft}});
  }
  solution["contacts"] = contacts;
  if (lift != nullptr) {
    solution["lift_test"] = {{"held", lift->held},
                             {"object_mass_kg", lift->object_mass_kg},
                             {"self_locking", lift->self_locking},
                             {"settle_displacement_m", lift->settle_displacement_m},
                             {"settle_rotation_rad", lift->settle_rotation_rad},
                             {"max_displacement_m", lift->max_displacement_m},
                             {"max_rotation_rad", lift->max_rotation_rad},
                             {"initial_penetration_m", lift->initial_penetration_m},
                             {"held_per_direction", lift->held_per_direction},
                             {"displacement_per_direction_m", lift->displacement_per_direction_m},
                             {"rotation_per_direction_rad", lift->rotation_per_direction_rad},
                             {"directions_run", lift->directions_run},
                             {"initial_contact_links", lift->initial_contact_links},
                             {"initial_contact_fingers", lift->initial_contact_fingers},
                             {"simulated_s", lift->simulated_s}};
  }
  return solution;
}

// Plans for the time limit on the planner's threads, or the fixed work on
// this thread (the planner's per-thread ODE state is set up by its first
// slice and torn down with it, also on this thread).
void plan(planner::online::OnlineGraspPlanner& planner, SliceClock& slice_clock,
          const PlanOptions& options) {
  if (options.work_slices > 0) {
    for (std::size_t slice = 0; slice < options.work_slices; ++slice) {
      planner.run_deterministic_slice();
      slice_clock.advance_ns(static_cast<std::int64_t>(std::llround(kSlice_s * 1e9)));
    }
    return;
  }
  planner::online::StdThreadExecutor executor;
  if (!planner.start(executor)) {
    planner.stop();
    throw std::runtime_error("could not start the planner threads");
  }
  std::this_thread::sleep_for(std::chrono::duration<double>(options.time_limit_s));
  planner.stop();
}

// report["solutions"] (best first) and, with --lift-test, each solution's
// lift test and the share held; the lift test runs here, on this thread.
void add_solutions(const planner::models::HandModel& hand,
                   const planner::models::ObjectModel& object,
                   const planner::online::OnlineGraspPlanner& planner, const PlanOptions& options,
                   nlohmann::json& report) {
  nlohmann::json solutions = nlohmann::json::array();
  std::unique_ptr<planner::models::OdeThreadScope> ode;
  std::unique_ptr<planner::closing::LiftTest> lift_test;
  if (options.lift_test) {
    ode = std::make_unique<planner::models::OdeThreadScope>();
    lift_test = std::make_unique<planner::closing::LiftTest>(hand, object,
                                                             planner::closing::LiftTestConfig{});
  }
  std::size_t held = 0;
  for (std::size_t rank = 0; rank < planner.pipeline().solution_count(); ++rank) {
    const auto& grasp = planner.pipeline().solution(rank);
    if (lift_test) {
      const std::size_t dofs = grasp.solution.dof_count;
      const auto lift =
          lift_test->run(planner::from_row_major(grasp.solution.X_ObjectHand),
                         std::span<const double>(grasp.solution.closed_dofs_rad.data(), dofs),
                         std::span<const double>(grasp.breakaway_at.data(), dofs));
      held += lift.held ? 1 : 0;
      solutions.push_back(solution_json(hand, grasp, &lift));
    } else {
      solutions.push_back(solution_json(hand, grasp, nullptr));
    }
  }
  if (lift_test) {
    report["lift_success_rate"] =
        solutions.empty()
            ? nlohmann::json(nullptr)
            : nlohmann::json(static_cast<double>(held) / static_cast<double>(solutions.size()));
  }
  report["solutions"] = solutions;
}

void add_counters(const planner::online::OnlineGraspPlanner& planner, const PlanOptions& options,
                  nlohmann::json& report) {
  const auto counters = planner.pipeline().counters();
  const bool deterministic = options.work_slices > 0;
  // Deterministic: simulated time, a slice's solutions counted at its end.
  report["time_to_first_solution_s"] =
      counters.first_solution_ns >= 0
          ? nlohmann::json(
                1e-9 * static_cast<double>(counters.first_solution_ns - counters.started_ns) +
                (deterministic ? kSlice_s : 0.0))
          : nlohmann::json(nullptr);
  report["stage1_evals"] = planner.stage1_evaluations();
  report["stage1_steps"] = counters.stage1_steps;
  report["stage2_closings"] = counters.stage2_closings;
  report["stage2_capped"] = counters.stage2_capped;
  report["stage1_restarts"] = counters.restarts;
  report["stage2_accepted"] = counters.stage2_accepted;
  report["stage2_invalid_start"] = counters.stage2_invalid_start;
  report["stage2_no_force_closure"] = counters.stage2_no_force_closure;
  report["stage2_below_threshold"] = counters.stage2_below_threshold;
  report["stage2_invalid_posture"] = counters.stage2_invalid_posture;
  report["candidates_dropped"] = counters.candidates_dropped;
  report["tester_threads"] = deterministic ? 0 : options.threads;
  report["deterministic_work_slices"] = options.work_slices;
}

int run(const PlanOptions& options) {
  const planner::models::HandModel hand = planner::models::load_hand(options.hand);
  // Mesh links collide as their convex hulls: say how well each fits.
  const std::vector<planner::models::LinkHullFit> fits = planner::models::mesh_hull_fits(hand);
  if (!fits.empty()) {
    std::fprintf(stderr, "grasp-tool plan: mesh links collide as convex hulls:\n%s",
                 planner::models::format_hull_fits(fits).c_str());
  }
  planner::models::ObjectModel object =
      planner::models::load_object_by_name_or_path(options.object, options.object_scale);
  if (options.density_kg_per_m3 > 0.0) {
    object.density_kg_per_m3 = options.density_kg_per_m3;
  }
  const Vector3 center_Object = object.mass.center_of_mass_m;
  const Pose X_ObjectWrist = wrist_pose(hand, center_Object, options.approach_from);

  const bool deterministic = options.work_slices > 0;
  planner::online::SteadyMonotonicClock steady_clock;
  SliceClock slice_clock;
  const planner::MonotonicClock& clock =
      deterministic ? static_cast<const planner::MonotonicClock&>(slice_clock) : steady_clock;
  planner::LatestValueBox<planner::online::HandPoseInput> hand_box;
  planner::LatestValueBox<planner::online::SolutionSnapshot> snapshot_box;
  planner::online::OnlineGraspPlannerConfig config;
  config.tester_count = deterministic ? 1 : options.threads;
  config.seed = options.seed;
  // The report gives each solution's wrench-space volume; the planner itself
  // ranks by epsilon alone and leaves the volume out (grasp_check.hpp).
  config.check.compute_volume = true;
  config.pipeline.deterministic_stage1_steps = kSliceStage1Steps;
  config.pipeline.deterministic_tests = kSliceTests;
  planner::online::OnlineGraspPlanner planner(hand, object, config, clock, hand_box, snapshot_box,
                                              X_ObjectWrist);
  plan(planner, slice_clock, options);

  nlohmann::json report;
  add_solutions(hand, object, planner, options, report);
  add_counters(planner, options, report);
  report["object_mass_kg"] = object.mass_kg();
  report["X_ObjectWrist"] = planner::to_row_major(X_ObjectWrist);
  char summary[160];
  std::snprintf(summary, sizeof summary, "%zu solutions, %llu closings, first after %s s",
                report["solutions"].size(),
                static_cast<unsigned long long>(planner.pipeline().counters().stage2_closings),
                report["time_to_first_solution_s"].dump().c_str());
  if (options.json) {
    std::printf("%s\n", report.dump(2).c_str());
  } else {
    std::printf("%s\n", summary);
  }
  if (!options.html_path.empty()) {
    const std::string mode =
        deterministic ? std::to_string(options.work_slices) + " slices of fixed work"
                      : "a " + nlohmann::json(options.time_limit_s).dump() + " s time limit";
    grasp_tool::write_plan_report(options.html_path, hand, object, X_ObjectWrist, report, summary,
                                  mode);
  }
  return cli::kExitOk;
}

}  // namespace

int run_plan_command(std::span<const std::string_view> arguments) {
  PlanOptions options;
  if (const std::optional<int> exit_code = parse_options(arguments, options)) {
    return *exit_code;
  }
  try {
    return run(options);
  } catch (const std::exception& error) {
    std::fprintf(stderr, "grasp-tool plan: %s\n", error.what());
    return cli::kExitUsage;
  }
}
