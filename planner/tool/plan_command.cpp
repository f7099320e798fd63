// grasp-tool plan: runs the on-line planner for a hand and an object with the
// wrist held 15 cm from the object's centre along --approach-from, pointing
// at it, for --time-limit seconds (threads) or a fixed amount of work
// (--deterministic / --work: one thread, same output bytes for a seed), and
// prints the solutions as JSON: per solution the closed DOFs, every URDF
// joint's value after breakaway, each DOF's breakaway state and the link
// poses, so an outside tool can rebuild the posture.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <memory>
#include <nlohmann/json.hpp>
#include <span>
#include <stdexcept>
#include <string>
#include <string_view>
#include <thread>

#include "planner/closing/lift_test.hpp"
#include "planner/core/direction_text.hpp"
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
  // > 0: deterministic, this many slices of fixed work instead of the time
  // limit.
  std::size_t work_slices = 0;
  bool time_limit_given = false;
  double density_kg_per_m3 = 0.0;  // > 0: replaces the object's density
};

void print_plan_usage(std::FILE* stream) {
  std::fputs(
      "usage: grasp-tool plan --hand NAME --object PATH_OR_BUILTIN [--object-scale S]\n"
      "                       [--approach-from x,y,z] [--time-limit SECONDS] [--seed N]\n"
      "                       [--threads N] [--deterministic] [--work SLICES]\n"
      "                       [--lift-test] [--density KG_PER_M3] --json\n"
      "\n"
      "Runs the on-line planner with the wrist 15 cm from the object's centre along\n"
      "--approach-from (object frame, default 1,0,0), pointing at it.\n"
      "--threads: stage-2 tester threads (default: all cores but one).\n"
      "--deterministic: fixed work instead of --time-limit, on this thread: 10 slices\n"
      "  (--work SLICES) of 2000 stage-1 steps and 6 closings each, time counted as\n"
      "  0.2 s per slice (a slice's solutions at its end); the output is the same\n"
      "  bytes for the same arguments.\n"
      "--density: the object's density for the lift test (mass = density x volume).\n"
      "\nhands:",
      stream);
  for (const std::string& name : planner::models::builtin_hand_names()) {
    std::fprintf(stream, " %s", name.c_str());
  }
  std::fputs("\nbuilt-in objects:\n", stream);
  for (const auto& info : planner::models::builtin_objects()) {
    std::fprintf(stream, "  %-10s %s\n", info.name.c_str(), info.description.c_str());
  }
}

double parse_number(std::string_view flag, const char* text) {
  char* end = nullptr;
  const double value = std::strtod(text, &end);
  if (end == text || *end != '\0' || !std::isfinite(value)) {
    throw std::invalid_argument(std::string(flag) + ": not a number: '" + text + "'");
  }
  return value;
}

Vector3 parse_direction(const char* text) {
  const std::optional<Vector3> direction = planner::parse_direction_text(text);
  if (!direction) {
    throw std::invalid_argument(std::string("--approach-from: expected x,y,z (non-zero), got '") +
                                text + "'");
  }
  return *direction;
}

PlanOptions parse(std::span<char*> arguments) {
  PlanOptions options;
  for (std::size_t i = 0; i < arguments.size(); ++i) {
    const std::string_view flag = arguments[i];
    auto value = [&]() -> const char* {
      if (i + 1 >= arguments.size()) {
        throw std::invalid_argument(std::string(flag) + ": missing value");
      }
      return arguments[++i];
    };
    if (flag == "--hand") {
      options.hand = value();
    } else if (flag == "--object") {
      options.object = value();
    } else if (flag == "--object-scale") {
      options.object_scale = parse_number(flag, value());
      if (!(options.object_scale > 0.0)) {
        throw std::invalid_argument("--object-scale: must be > 0");
      }
    } else if (flag == "--approach-from") {
      options.approach_from = parse_direction(value());
    } else if (flag == "--time-limit") {
      options.time_limit_s = parse_number(flag, value());
      options.time_limit_given = true;
      if (!(options.time_limit_s > 0.0) || options.time_limit_s > 3600.0) {
        throw std::invalid_argument("--time-limit: must be in (0, 3600] seconds");
      }
    } else if (flag == "--deterministic") {
      if (options.work_slices == 0) {
        options.work_slices = kDefaultWorkSlices;
      }
    } else if (flag == "--work") {
      const double slices = parse_number(flag, value());
      if (slices < 1.0 || slices > 100000.0 || slices != std::floor(slices)) {
        throw std::invalid_argument("--work: a whole number of slices in [1, 100000]");
      }
      options.work_slices = static_cast<std::size_t>(slices);
    } else if (flag == "--density") {
      options.density_kg_per_m3 = parse_number(flag, value());
      if (!(options.density_kg_per_m3 > 0.0)) {
        throw std::invalid_argument("--density: must be > 0 kg/m^3");
      }
    } else if (flag == "--seed") {
      options.seed = static_cast<std::uint64_t>(parse_number(flag, value()));
    } else if (flag == "--threads") {
      const double threads = parse_number(flag, value());
      if (threads < 1.0 || threads > 64.0) {
        throw std::invalid_argument("--threads: must be in [1, 64]");
      }
      options.threads = static_cast<std::size_t>(threads);
    } else if (flag == "--lift-test") {
      options.lift_test = true;
    } else if (flag == "--json") {
      options.json = true;
    } else {
      throw std::invalid_argument("unknown option '" + std::string(flag) + "'");
    }
  }
  if (options.hand.empty() || options.object.empty()) {
    throw std::invalid_argument("--hand and --object are required");
  }
  if (options.work_slices > 0 && options.time_limit_given) {
    throw std::invalid_argument("--time-limit and --deterministic/--work exclude each other");
  }
  return options;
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

int run(const PlanOptions& options) {
  const planner::models::HandModel hand = planner::models::load_hand(options.hand);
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
  config.pipeline.deterministic_stage1_steps = kSliceStage1Steps;
  config.pipeline.deterministic_tests = kSliceTests;
  planner::online::OnlineGraspPlanner planner(hand, object, config, clock, hand_box, snapshot_box,
                                              X_ObjectWrist);
  if (deterministic) {
    // On this thread; the planner's per-thread ODE state is set up by its
    // first slice and torn down with it, also on this thread.
    for (std::size_t slice = 0; slice < options.work_slices; ++slice) {
      planner.run_deterministic_slice();
      slice_clock.advance_ns(static_cast<std::int64_t>(std::llround(kSlice_s * 1e9)));
    }
  } else {
    planner::online::StdThreadExecutor executor;
    if (!planner.start(executor)) {
      planner.stop();
      throw std::runtime_error("could not start the planner threads");
    }
    std::this_thread::sleep_for(std::chrono::duration<double>(options.time_limit_s));
    planner.stop();
  }

  const auto counters = planner.pipeline().counters();
  nlohmann::json report;
  nlohmann::json solutions = nlohmann::json::array();
  // The lift test runs here, after planning, on this thread.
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
  report["object_mass_kg"] = object.mass_kg();
  report["X_ObjectWrist"] = planner::to_row_major(X_ObjectWrist);
  if (options.json) {
    std::printf("%s\n", report.dump(2).c_str());
  } else {
    std::printf("%zu solutions, %llu closings, first after %s s\n", solutions.size(),
                static_cast<unsigned long long>(counters.stage2_closings),
                report["time_to_first_solution_s"].dump().c_str());
  }
  return 0;
}

}  // namespace

int run_plan_command(std::span<char*> arguments) {
  for (const char* argument : arguments) {
    if (std::string_view(argument) == "--help" || std::string_view(argument) == "-h") {
      print_plan_usage(stdout);
      return 0;
    }
  }
  PlanOptions options;
  try {
    options = parse(arguments);
  } catch (const std::exception& error) {
    std::fprintf(stderr, "grasp-tool plan: %s\n\n", error.what());
    print_plan_usage(stderr);
    return 2;
  }
  try {
    return run(options);
  } catch (const std::exception& error) {
    std::fprintf(stderr, "grasp-tool plan: %s\n", error.what());
    return 2;
  }
}
