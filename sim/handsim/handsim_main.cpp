// handsim: runs the real firmware and planner against simulated devices
// (the simulation composition root; the wiring is in session_runner.cpp).
#include <array>
#include <cstdio>
#include <fstream>
#include <optional>
#include <span>
#include <stdexcept>
#include <string>
#include <string_view>

#include "allocation_counter/allocation_counter.hpp"
#include "cli/command_line.hpp"
#include "cli/validators.hpp"
#include "planner/core/direction_text.hpp"
#include "sim/scenario_loader.hpp"
#include "sim/session_report.hpp"
#include "sim/session_runner.hpp"
#include "tasks_command.hpp"

namespace {

constexpr int kExitFailed = cli::kExitFailure;  // ran, but the scenario's expectations did not hold
constexpr int kExitUsage = cli::kExitUsage;     // bad command line or scenario file

constexpr const char* kRunDescription =
    "Runs a simulated interactive grasping session: the real firmware (RT loop,\n"
    "interaction state machine, safety envelope, Barrett and Flock drivers) and the\n"
    "real on-line planner against the simulated hand, tracker and user, in lockstep\n"
    "on simulated time (deterministic for a seed), or with --realtime on the real\n"
    "monotonic clock (RT loop and planner on their own threads, best effort; results\n"
    "vary with thread timing). The controller is configured by handctl's file\n"
    "(--config; default firmware/config/handctl.yaml of the source tree, else\n"
    "/etc/handctl/handctl.yaml) with the scenario's keys laid over it. No scenario: the\n"
    "default one (Barrett hand, built-in cylinder). Exit 0 when the scenario's\n"
    "expectations hold, 1 when not, 2 on bad input.";

struct RunArguments {
  std::string scenario_path;
  std::string config_path;
  std::string object;
  std::optional<std::array<double, 3>> approach_from;
  std::optional<std::uint64_t> seed;
  std::string report_path;
  std::string replay_path;
  std::string export_scene_path;
  std::string html_path;
  bool realtime = false;
  bool quiet = false;
};

void add_scenario_overrides(CLI::App& app, RunArguments& run) {
  app.add_option("--object", run.object,
                 "replaces the scenario's object (a built-in\nor a mesh file)")
      ->type_name("PATH_OR_BUILTIN");
  app.add_option_function<std::string>(
         "--approach-from",
         [&run](const std::string& text) {
           const planner::Vector3 direction = *planner::parse_direction_text(text.c_str());
           run.approach_from = {direction.x(), direction.y(), direction.z()};
         },
         "replaces the first approach direction (object\n"
         "frame, from the object toward the hand)")
      ->type_name("x,y,z")
      ->check(cli::text_check("x,y,z (not all zero)", [](const std::string& text) {
        return planner::parse_direction_text(text.c_str()).has_value();
      }));
  app.add_option_function<std::uint64_t>(
         "--seed", [&run](std::uint64_t seed) { run.seed = seed; }, "replaces the scenario's seed")
      ->type_name("N")
      ->transform(cli::whole_number());
}

// nullopt: parsed; else the exit code.
std::optional<int> parse_run(std::span<const std::string_view> arguments, RunArguments& run) {
  cli::CommandLine command_line("handsim run", kRunDescription);
  CLI::App& app = command_line.app();
  app.add_option("SCENARIO.yaml", run.scenario_path, "the scenario (default: the built-in one)")
      ->type_name("");
  app.add_option("--config", run.config_path, "handctl's configuration")->type_name("FILE.yaml");
  add_scenario_overrides(app, run);
  app.add_option("--report", run.report_path, "write the JSON report here")->type_name("FILE.json");
  app.add_option("--replay", run.replay_path, "one line per 20 ms of the session")
      ->type_name("FILE.jsonl");
  app.add_option("--export-scene", run.export_scene_path,
                 "the final hand links, object and support")
      ->type_name("FILE.obj");
  app.add_option("--html", run.html_path,
                 "a self-contained HTML report: 3-D replay,\nplots and summary")
      ->type_name("FILE.html");
  app.add_flag("--realtime", run.realtime, "on the real clock, not in lockstep");
  app.add_flag("--quiet", run.quiet, "no progress lines on stderr");
  return command_line.parse(arguments);
}

// The scenario file (or the default one) with the command line's overrides.
sim::Scenario scenario_of(const RunArguments& run) {
  sim::Scenario scenario = run.scenario_path.empty() ? sim::default_scenario()
                                                     : sim::load_scenario_file(run.scenario_path);
  if (!run.object.empty()) {
    scenario.object = run.object;
  }
  if (run.approach_from) {
    scenario.approaches_from.front() = *run.approach_from;
  }
  if (run.seed) {
    scenario.seed = *run.seed;
  }
  return scenario;
}

int run_command(std::span<const std::string_view> arguments) {
  RunArguments run;
  if (const std::optional<int> exit_code = parse_run(arguments, run)) {
    return *exit_code;
  }
  sim::Scenario scenario;
  try {
    scenario = scenario_of(run);
  } catch (const sim::ScenarioError& error) {
    std::fprintf(stderr, "handsim run: %s\n", error.what());
    return kExitUsage;
  }

  sim::SessionOptions options;
  options.scenario = scenario;
  options.config_path = run.config_path;
  options.thread_allocations = &allocation_counter::thread_allocation_count;
  options.replay_path = run.replay_path;
  options.export_scene_path = run.export_scene_path;
  options.html_path = run.html_path;
  if (!run.quiet) {
    options.progress = [](const std::string& line) { std::fprintf(stderr, "%s\n", line.c_str()); };
  }
  sim::SessionResult result;
  try {
    result = run.realtime ? sim::run_realtime_session(options) : sim::run_lockstep_session(options);
  } catch (const std::invalid_argument& error) {
    std::fprintf(stderr, "handsim run: %s\n", error.what());  // unknown object, bad mesh
    return kExitUsage;
  } catch (const std::exception& error) {
    std::fprintf(stderr, "handsim run: %s\n", error.what());
    return kExitUsage;
  }
  const bool met = sim::check_expectations(scenario.expect, result);
  std::fputs(sim::summary_text(result).c_str(), stdout);
  if (!run.report_path.empty()) {
    std::ofstream report(run.report_path);
    report << sim::report_json(result);
    if (!report) {
      std::fprintf(stderr, "handsim run: %s: cannot write the report\n", run.report_path.c_str());
      return kExitUsage;
    }
  }
  return met ? cli::kExitOk : kExitFailed;
}

int tasks_command(std::span<const std::string_view> arguments) {
  return handsim::run_tasks_command(arguments);
}

constexpr std::array<cli::Command, 2> kCommands{{
    {"run", "a simulated interactive grasping session", run_command},
    {"tasks", "task completion with a simulated user (time to a held grasp)", tasks_command},
}};

}  // namespace

int main(int argc, char** argv) {
  return cli::run_program("handsim",
                          "The simulator: the real firmware and planner against simulated devices.",
                          kCommands, argc, argv);
}
