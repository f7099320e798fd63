// grasp-tool bench [--json] [--quick]: runs the measurement functions the
// planner modules expose (epsilon speed, stage-1 throughput, stage-2 closing
// rate, time to first solution, lift success) and prints one JSON object
// with the figures, the machine, and a "missing" list: a figure that could
// not be measured (not in this build, or no solution to time) is null and
// named there, never estimated.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <thread>
#include <vector>

#include "cli/command_line.hpp"
#include "cli/validators.hpp"
#include "planner/quality/qhull_quality.hpp"
#include "planner/quality/quality_bench.hpp"
#include "planner/search/stage1_bench.hpp"
// Stage 2's measurements arrive with the stage-2 work (issue 6); until its
// header is in the tree the figures are reported missing.
#if __has_include("planner/online/stage2_bench.hpp")
#include "planner/online/stage2_bench.hpp"
#include "planner/online/std_thread_executor.hpp"
#include "planner/online/user_success_bench.hpp"
#define GRASP_TOOL_HAS_STAGE2_BENCH 1
#else
#define GRASP_TOOL_HAS_STAGE2_BENCH 0
#endif

namespace {

struct BenchOptions {
  bool json = false;
  bool quick = false;  // small counts: a smoke run of every measurement
  // User-success runs per object and mode (0: the default, 17 per object,
  // 204 over the 12 built-ins).
  std::size_t runs_per_object = 0;
};

// nullopt: parsed; else the exit code.
std::optional<int> parse_options(std::span<const std::string_view> arguments,
                                 BenchOptions& options) {
  cli::CommandLine command_line(
      "grasp-tool bench",
      "Measures the planner on this machine: epsilon (fast vs Qhull; the Qhull\n"
      "time is the machine yardstick), stage-1 evaluations/s, stage-2\n"
      "closings/s, and what the user gets: per built-in object N random user\n"
      "approaches (default 17: 204 runs), each run with the stage-1 seed\n"
      "pre-grasps on and then off, the threaded planner until it shows a grasp\n"
      "(1 s limit); the first grasp shown is checked for links inside the\n"
      "object (ray-parity containment) and lift-tested. User success = shown\n"
      "within 1 s, valid and held; unsolved runs fail. About 6 minutes in\n"
      "full on a quiet 2-core machine; --quick uses small counts (seconds;\n"
      "figures are rough).\n"
      "\n"
      "A user approach: direction from level to straight above, aim point up to\n"
      "30 % of the object's radius off its centre, wrist roll within +-90 deg,\n"
      "the palm 5-15 cm short of where it would first touch the object, the\n"
      "direction raised in 5 deg steps until that path misses the table or\n"
      "stand.");
  CLI::App& app = command_line.app();
  app.add_flag("--json", options.json, "print the report as JSON");
  app.add_flag("--quick", options.quick, "small counts: a smoke run of every figure");
  app.add_option("--runs-per-object", options.runs_per_object,
                 "user approaches per object and mode\n(default 17)")
      ->type_name("N")
      ->transform(cli::whole_number(1, 10000));
  return command_line.parse(arguments);
}

std::string cpu_model() {
  std::ifstream cpuinfo("/proc/cpuinfo");
  std::string line;
  while (std::getline(cpuinfo, line)) {
    for (const std::string_view key : {"model name", "Model", "Hardware"}) {
      if (line.starts_with(key)) {
        const auto colon = line.find(':');
        if (colon != std::string::npos) {
          const auto start = line.find_first_not_of(" \t", colon + 1);
          return start == std::string::npos ? std::string() : line.substr(start);
        }
      }
    }
  }
  return {};
}

nlohmann::json number_or_null(double value) {
  return std::isfinite(value) ? nlohmann::json(value) : nlohmann::json(nullptr);
}

// Sets report[key] to value, or to null with key added to "missing" and
// the reason to "notes".
void put(nlohmann::json& report, const char* key, std::optional<double> value,
         const std::string& why_missing = {}) {
  if (value && std::isfinite(*value)) {
    report[key] = *value;
    return;
  }
  report[key] = nullptr;
  report["missing"].push_back(key);
  if (!why_missing.empty()) {
    report["notes"][key] = why_missing;
  }
}

// Epsilon (fast vs Qhull, the machine's yardstick) and stage 1 on one core.
void add_epsilon_and_stage1(const BenchOptions& options, nlohmann::json& report) {
  // Epsilon: medians over rounds of 16 four-contact grasps.
  const int epsilon_rounds = options.quick ? 3 : 31;
  const planner::quality::EpsilonSpeed epsilon =
      planner::quality::measure_epsilon_speed(epsilon_rounds);
  put(report, "epsilon_fast_us_4c", epsilon.epsilon_fast_us_4c);
  put(report, "epsilon_qhull_us_4c", epsilon.epsilon_qhull_us_4c);
  put(report, "epsilon_speedup_vs_qhull", epsilon.epsilon_speedup_vs_qhull);
  // Like for like (issue 19): the same work on both sides, and epsilon alone
  // with Qhull at its fastest exact options.
  put(report, "epsilon_volume_fast_us_4c", epsilon.epsilon_volume_fast_us_4c);
  put(report, "epsilon_volume_speedup_vs_qhull", epsilon.epsilon_volume_speedup_vs_qhull);
  put(report, "epsilon_qhull_fastest_us_4c", epsilon.epsilon_qhull_fastest_us_4c);
  put(report, "epsilon_speedup_vs_qhull_fastest", epsilon.epsilon_speedup_vs_qhull_fastest);
  report["epsilon_details"] = {
      {"qhull_options_epsilon_and_volume",
       std::string(planner::quality::QhullQuality::kDefaultOptions) + " + qh_getarea"},
      {"qhull_options_epsilon_only", planner::quality::QhullQuality::kEpsilonOnlyOptions},
      {"epsilon_max_relative_difference", epsilon.epsilon_max_relative_difference},
      {"volume_max_relative_difference", epsilon.volume_max_relative_difference},
      {"like_for_like",
       "epsilon_volume_speedup_vs_qhull: both compute epsilon and volume from the whole hull; "
       "epsilon_speedup_vs_qhull_fastest: epsilon alone on both sides; "
       "epsilon_speedup_vs_qhull (Qhull epsilon+volume vs fast epsilon) is not like for like"}};
  report["notes"]["epsilon_speedup_vs_qhull"] =
      "Qhull epsilon+volume against the fast epsilon alone: not like for like; see "
      "epsilon_volume_speedup_vs_qhull and epsilon_speedup_vs_qhull_fastest";
  report["medians"]["epsilon"] = {{"rounds", epsilon_rounds}, {"over", "rounds of 16 grasps"}};
  // The yardstick of this machine's speed, set beside every absolute figure:
  // Qhull's epsilon on the same 4-contact grasps (machine.yardstick_*).
  report["machine"]["yardstick_epsilon_qhull_us_4c"] = epsilon.epsilon_qhull_us_4c;

  // Stage 1 on one core.
  planner::search::Stage1ThroughputOptions stage1_options;
  if (options.quick) {
    stage1_options.steps = 1000;
    stage1_options.warm_up_steps = 100;
    stage1_options.steps_per_approach = 250;
  }
  const planner::search::Stage1Throughput stage1 =
      planner::search::measure_stage1_throughput(stage1_options);
  put(report, "stage1_evals_per_s", stage1.stage1_evals_per_s);
  put(report, "stage1_evals_per_s_mesh", stage1.stage1_evals_per_s_mesh);
  nlohmann::json meshes = nlohmann::json::array();
  for (const planner::search::Stage1MeshThroughput& mesh : stage1.meshes) {
    // Per core: what one core does whatever else runs on the machine.
    const std::string key = "stage1_evals_per_cpu_s_" + mesh.mesh;
    put(report, key.c_str(), mesh.evals_per_cpu_s);
    meshes.push_back({{"mesh", mesh.mesh},
                      {"triangles", mesh.triangles},
                      {"convex", mesh.convex},
                      {"approaches", mesh.approaches},
                      {"steps", mesh.steps},
                      {"evaluations", mesh.evaluations},
                      {"legal", mesh.legal},
                      {"rejected", mesh.rejected},
                      {"legal_fraction", number_or_null(mesh.legal_fraction)},
                      {"evals_per_s", number_or_null(mesh.evals_per_s)},
                      {"evals_per_cpu_s", number_or_null(mesh.evals_per_cpu_s)},
                      {"ode_queries", mesh.ode_queries},
                      {"ode_query_fraction", number_or_null(mesh.ode_query_fraction)}});
  }
  report["stage1_meshes"] = meshes;
  report["notes"]["stage1_meshes"] =
      "Barrett hand, " + std::to_string(stage1_options.approaches) + " approaches per mesh (" +
      "45 deg above, azimuths evenly spread), " +
      std::to_string(stage1_options.steps_per_approach) + " annealing steps each after " +
      std::to_string(stage1_options.warm_up_steps) +
      " untimed; an evaluation is a placed hand checked for legality, legal + rejected = "
      "evaluations; evals_per_cpu_s per second of the measuring thread's CPU time";
  report["stage1_details"] = {{"steps", stage1_options.steps},
                              {"evals_per_cpu_s", stage1.stage1_evals_per_cpu_s},
                              {"evals_per_cpu_s_mesh", stage1.stage1_evals_per_cpu_s_mesh},
                              {"primitive_triangles", stage1.primitive_triangles},
                              {"mesh_triangles", stage1.mesh_triangles},
                              {"legal_fraction", stage1.legal_fraction},
                              {"ode_query_fraction", stage1.ode_query_fraction}};
}

void add_stage1_convergence(const BenchOptions& options, nlohmann::json& report) {
  // Stage-1 convergence: steps and CPU time until the first negative-energy
  // candidate (potential force closure), built-in objects x 8 approaches. A
  // run that never gets there counts at the step limit (censored), so the
  // median is reported only when at least half the runs got there.
  planner::search::Stage1ConvergenceOptions convergence_options;
  if (options.quick) {
    convergence_options.directions = 2;
    convergence_options.max_steps = 1000;
  }
  const planner::search::Stage1Convergence convergence =
      planner::search::measure_stage1_convergence(convergence_options);
  const bool half_converged = convergence.runs > 0 && 2 * convergence.converged >= convergence.runs;
  const std::string runs_reached =
      std::to_string(convergence.converged) + " of " + std::to_string(convergence.runs);
  const std::string convergence_note =
      runs_reached + " runs reached a negative energy within " +
      std::to_string(convergence.max_steps) +
      " steps; median over all runs with the others counted at the step limit (lower median), "
      "null when fewer than half reached it; time is this thread's CPU time";
  put(report, "stage1_first_negative_steps_median",
      half_converged ? std::optional<double>(convergence.median_steps_censored) : std::nullopt);
  put(report, "stage1_first_negative_ms_median",
      half_converged ? std::optional<double>(1e3 * convergence.median_cpu_s_censored)
                     : std::nullopt);
  report["stage1_first_negative_runs"] = runs_reached;
  report["notes"]["stage1_first_negative_steps_median"] = convergence_note;
  report["notes"]["stage1_first_negative_ms_median"] = convergence_note;
  report["medians"]["stage1_first_negative"] = {
      {"runs", convergence.runs},
      {"converged", convergence.converged},
      {"max_steps", convergence.max_steps},
      {"over", "built-in objects x " + std::to_string(convergence_options.directions) +
                   " approach directions"}};
}

#if GRASP_TOOL_HAS_STAGE2_BENCH
planner::online::Stage2BenchOptions stage2_bench_options(const BenchOptions& options) {
  planner::online::Stage2BenchOptions stage2_options;
  if (options.quick) {
    stage2_options.objects = {"cylinder"};
    stage2_options.time_limit_s = 0.5;
    stage2_options.candidates_per_object = 4;
    stage2_options.stage1_steps_per_direction = 300;
    stage2_options.lift_tests_per_run = 1;
  }
  return stage2_options;
}

void add_stage2_closings(const planner::online::Stage2BenchOptions& stage2_options,
                         nlohmann::json& report) {
  const planner::online::Stage2Bench stage2 =
      planner::online::measure_stage2_closings(stage2_options);
  put(report, "stage2_closings_per_s",
      stage2.stage2_closings_timed > 0 ? std::optional<double>(stage2.stage2_closings_per_s)
                                       : std::nullopt,
      "no closing was timed");
  nlohmann::json materials = nlohmann::json::array();
  for (const auto& rate : stage2.force_closure_by_material) {
    materials.push_back(
        {{"material", rate.material},
         {"fingertip_friction", rate.fingertip_friction},
         {"closings", rate.closings},
         {"force_closure", rate.force_closure},
         {"accepted", rate.accepted},
         {"force_closure_rate",
          rate.closings > 0 ? number_or_null(rate.force_closure_rate) : nlohmann::json(nullptr)}});
  }
  report["stage2_details"] = {{"closings_timed", stage2.stage2_closings_timed},
                              {"closings_per_wall_s", stage2.stage2_closings_per_wall_s},
                              {"force_closure_by_material", materials}};
}

nlohmann::json user_success_mode_json(const planner::online::UserSuccessMode& mode) {
  nlohmann::json objects = nlohmann::json::array();
  for (const auto& row : mode.objects) {
    objects.push_back({{"object", row.name},
                       {"runs", row.runs},
                       {"solved", row.solved},
                       {"valid", row.valid},
                       {"held", row.held},
                       {"success_rate", row.success.rate},
                       {"success_wilson95", {row.success.low, row.success.high}}});
  }
  return nlohmann::json{{"seeds", mode.seeds},
                        {"runs", mode.runs},
                        {"successes", mode.successes},
                        {"success_rate", mode.success.rate},
                        {"success_wilson95", {mode.success.low, mode.success.high}},
                        {"solved", mode.solved},
                        {"time_to_first_solution_s_median", mode.time_to_first_solution_s_median},
                        {"time_to_first_solution_s_p95", mode.time_to_first_solution_s_p95},
                        {"first_shown_epsilon_median", mode.first_shown_epsilon_median},
                        {"lift_tests", mode.lift_tests},
                        {"lift_held", mode.lift_held},
                        {"solutions_checked", mode.solutions_checked},
                        {"solutions_invalid", mode.solutions_invalid},
                        {"deepest_link_depth_mm", 1e3 * mode.deepest_link_depth_m},
                        {"stage2_closings", mode.stage2_closings},
                        {"stage2_invalid_posture", mode.stage2_invalid_posture},
                        {"stage2_hold_checks", mode.stage2_hold_checks},
                        {"stage2_not_held", mode.stage2_not_held},
                        {"containment_check_cpu_s", mode.check_cpu_s},
                        {"objects", objects}};
}

void add_user_success(const BenchOptions& options, planner::online::StdThreadExecutor& executor,
                      nlohmann::json& report) {
  // What the user gets (issue 15): random user approaches, the first grasp
  // shown, checked for validity by containment and lift-tested; seeds on
  // and off over the same approaches.
  planner::online::UserSuccessOptions user_options;
  if (options.quick) {
    user_options.objects = {"cylinder", "torus"};
    user_options.runs_per_object = 2;
  }
  if (options.runs_per_object > 0) {
    user_options.runs_per_object = options.runs_per_object;
  }
  const planner::online::UserSuccessMode seeds_on =
      planner::online::measure_user_success(executor, user_options, true);
  const planner::online::UserSuccessMode seeds_off =
      planner::online::measure_user_success(executor, user_options, false);
  const auto censored_note = [&](const planner::online::UserSuccessMode& mode) {
    return std::to_string(mode.solved) + " of " + std::to_string(mode.runs) +
           " runs showed a grasp within " + std::to_string(user_options.time_limit_s) +
           " s; unsolved runs count as the limit, so a quantile is reported only when at least "
           "that share of runs was solved";
  };
  const auto solved_share = [](const planner::online::UserSuccessMode& mode) {
    return mode.runs > 0 ? static_cast<double>(mode.solved) / static_cast<double>(mode.runs) : 0.0;
  };
  put(report, "time_to_first_solution_s_median",
      solved_share(seeds_on) >= 0.5
          ? std::optional<double>(seeds_on.time_to_first_solution_s_median)
          : std::nullopt,
      censored_note(seeds_on));
  put(report, "time_to_first_solution_s_p95",
      solved_share(seeds_on) >= 0.95 ? std::optional<double>(seeds_on.time_to_first_solution_s_p95)
                                     : std::nullopt,
      censored_note(seeds_on));
  put(report, "lift_success_rate",
      seeds_on.lift_tests > 0 ? std::optional<double>(static_cast<double>(seeds_on.lift_held) /
                                                      static_cast<double>(seeds_on.lift_tests))
                              : std::nullopt,
      "no valid first-shown grasp was lift-tested");
  put(report, "user_success_rate",
      seeds_on.runs > 0 ? std::optional<double>(seeds_on.success.rate) : std::nullopt, "no run");
  put(report, "user_success_rate_seeds_off",
      seeds_off.runs > 0 ? std::optional<double>(seeds_off.success.rate) : std::nullopt, "no run");
  report["user_success"] = {
      {"seeds_on", user_success_mode_json(seeds_on)},
      {"seeds_off", user_success_mode_json(seeds_off)},
      {"method",
       "per object " + std::to_string(user_options.runs_per_object) +
           " random user approaches (direction level to " +
           std::to_string(static_cast<int>(user_options.max_elevation_deg)) +
           " deg, aim point up to 30 % of the max radius off the centre of mass, wrist roll "
           "within +-90 deg, palm 5-15 cm short of first touch, raised until its path misses "
           "the table or stand), the same approaches with the stage-1 seed pre-grasps on and "
           "off; success = a grasp shown within " +
           std::to_string(user_options.time_limit_s) +
           " s whose links reach at most 1 mm into the object (ray-parity containment of link "
           "volume samples every 1.5 mm, exact distance of those inside) and which holds the "
           "lift test; the planner's hold check is on, as shipped, so that lift test repeats "
           "the one the planner ran on the same grasp before showing it (a check of the "
           "pipeline, not of the physics); unsolved runs fail; Wilson 95 % intervals"}};
  report["medians"]["time_to_first_solution"] = {{"runs", seeds_on.runs},
                                                 {"over", "random user approaches, seeds on"}};
}

void add_energy_space_effect(const planner::online::Stage2BenchOptions& stage2_options,
                             nlohmann::json& report) {
  // Issue 5: the stage-1 energy space's effect on stage 2, same candidate
  // collection as the closing figures (--quick: its tiny counts).
  const planner::online::EnergySpaceComparison spaces =
      planner::online::measure_energy_space_effects(stage2_options);
  const auto space_json = [&](const planner::online::EnergySpaceEffect& effect) {
    const bool closed = effect.closings > 0;
    return nlohmann::json{
        {"objects", effect.objects},
        {"candidates", effect.candidates},
        {"closings", effect.closings},
        {"force_closure", effect.force_closure},
        {"force_closure_rate",
         closed ? number_or_null(effect.force_closure_rate) : nlohmann::json(nullptr)},
        {"accepted", effect.accepted},
        {"accepted_rate", closed ? number_or_null(effect.accepted_rate) : nlohmann::json(nullptr)},
        {"stage1_steps", effect.stage1_steps},
        {"stage1_cpu_s", effect.stage1_cpu_s},
        {"stage1_cpu_ms_per_candidate",
         effect.candidates > 0 ? number_or_null(1e3 * effect.stage1_cpu_s_per_candidate)
                               : nlohmann::json(nullptr)}};
  };
  report["stage1_energy_space_effect"] = {
      {"force_3d", space_json(spaces.force_3d)},
      {"wrench_6d", space_json(spaces.wrench_6d)},
      {"method",
       "objects x 8 bench directions, " +
           std::to_string(stage2_options.stage1_steps_per_direction) +
           " stage-1 steps each (same seeds), up to " +
           std::to_string(stage2_options.candidates_per_object) +
           " candidates per object, each closed once with the default GraspCheck and material; "
           "rates over converged closings; CPU of the collecting thread"}};
}
#endif

nlohmann::json run_bench(const BenchOptions& options) {
  nlohmann::json report;
  report["missing"] = nlohmann::json::array();
  report["notes"] = nlohmann::json::object();
  report["quick"] = options.quick;
  const std::string model = cpu_model();
  report["machine"] = {
      {"nproc", std::thread::hardware_concurrency()},
      {"cpu_model", model.empty() ? nlohmann::json(nullptr) : nlohmann::json(model)}};
  report["medians"] = nlohmann::json::object();
  add_epsilon_and_stage1(options, report);
  add_stage1_convergence(options, report);
#if GRASP_TOOL_HAS_STAGE2_BENCH
  const planner::online::Stage2BenchOptions stage2_options = stage2_bench_options(options);
  add_stage2_closings(stage2_options, report);
  planner::online::StdThreadExecutor executor;
  add_user_success(options, executor, report);
  add_energy_space_effect(stage2_options, report);
#else
  for (const char* key :
       {"stage2_closings_per_s", "time_to_first_solution_s_median", "time_to_first_solution_s_p95",
        "lift_success_rate", "user_success_rate", "user_success_rate_seeds_off"}) {
    put(report, key, std::nullopt, "stage-2 measurements are not in this build");
  }
#endif
  return report;
}

}  // namespace

int run_bench_command(std::span<const std::string_view> arguments) {
  BenchOptions options;
  if (const std::optional<int> exit_code = parse_options(arguments, options)) {
    return *exit_code;
  }
  const auto started = std::chrono::steady_clock::now();
  nlohmann::json report;
  try {
    report = run_bench(options);
  } catch (const std::exception& error) {
    std::fprintf(stderr, "grasp-tool bench: %s\n", error.what());
    return cli::kExitFailure;
  }
  report["bench_wall_s"] =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  if (options.json) {
    std::printf("%s\n", report.dump(2).c_str());
    return 0;
  }
  for (const auto& [key, value] : report.items()) {
    if (value.is_number() || value.is_null()) {
      std::printf("%-34s %s\n", key.c_str(), value.dump().c_str());
    }
  }
  std::printf("%-12s %9s %6s %10s %10s %8s %10s %10s\n", "stage-1 mesh", "triangles", "convex",
              "evals", "rejected", "legal", "evals/s", "evals/cpu_s");
  const auto as_double = [](const nlohmann::json& value) {
    return value.is_number() ? value.get<double>() : std::nan("");
  };
  for (const auto& mesh : report["stage1_meshes"]) {
    std::printf("%-12s %9zu %6s %10llu %10llu %8.3f %10.0f %10.0f\n",
                mesh["mesh"].get<std::string>().c_str(), mesh["triangles"].get<std::size_t>(),
                mesh["convex"].get<bool>() ? "yes" : "no",
                mesh["evaluations"].get<unsigned long long>(),
                mesh["rejected"].get<unsigned long long>(), as_double(mesh["legal_fraction"]),
                as_double(mesh["evals_per_s"]), as_double(mesh["evals_per_cpu_s"]));
  }
  if (!report["missing"].empty()) {
    std::printf("missing: %s\n", report["missing"].dump().c_str());
  }
  return 0;
}
