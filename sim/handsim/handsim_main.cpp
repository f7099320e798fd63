// handsim: runs the real firmware and planner against simulated devices
// (the simulation composition root; the wiring is in session_runner.cpp).
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <optional>
#include <span>
#include <stdexcept>
#include <string>
#include <string_view>

#include "allocation_counter/allocation_counter.hpp"
#include "planner/core/direction_text.hpp"
#include "sim/scenario_loader.hpp"
#include "sim/session_report.hpp"
#include "sim/session_runner.hpp"

namespace {

constexpr int kExitFailed = 1;  // ran, but the scenario's expectations did not hold
constexpr int kExitUsage = 2;   // bad command line or scenario file

void print_usage(std::FILE* stream) {
  std::fputs(
      "usage: handsim run [SCENARIO.yaml] [--config FILE.yaml] [--object PATH_OR_BUILTIN]\n"
      "                   [--approach-from x,y,z] [--seed N] [--report FILE.json]\n"
      "                   [--replay FILE.jsonl] [--export-scene FILE.obj] [--realtime] [--quiet]\n"
      "\n"
      "Runs a simulated interactive grasping session: the real firmware (RT loop,\n"
      "interaction state machine, safety envelope, Barrett and Flock drivers) and the\n"
      "real on-line planner against the simulated hand, tracker and user, in lockstep\n"
      "on simulated time (deterministic for a seed), or with --realtime on the real\n"
      "monotonic clock (RT loop and planner on their own threads, best effort; results\n"
      "vary with thread timing). The controller is configured by handctl's file\n"
      "(--config; default firmware/config/handctl.yaml of the source tree, else\n"
      "/etc/handctl/handctl.yaml) with the scenario's keys laid over it. No scenario: the\n"
      "default one (Barrett hand, built-in cylinder). --object / --approach-from replace the "
      "scenario's\n"
      "object and first approach direction (object frame, from the object toward the\n"
      "hand). Exit 0 when the scenario's expectations hold, 1 when not, 2 on bad input.\n",
      stream);
}

struct RunArguments {
  std::string scenario_path;
  std::string config_path;
  std::string object;
  std::optional<std::array<double, 3>> approach_from;
  std::optional<std::uint64_t> seed;
  std::string report_path;
  std::string replay_path;
  std::string export_scene_path;
  bool realtime = false;
  bool quiet = false;
};

class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

std::array<double, 3> parse_direction(const char* text) {
  const std::optional<planner::Vector3> direction = planner::parse_direction_text(text);
  if (!direction) {
    throw UsageError(std::string("--approach-from: expected x,y,z (not all zero), got '") + text +
                     "'");
  }
  return {direction->x(), direction->y(), direction->z()};
}

RunArguments parse_run(std::span<char*> arguments) {
  RunArguments run;
  for (std::size_t i = 0; i < arguments.size(); ++i) {
    const std::string_view flag = arguments[i];
    auto value = [&]() -> const char* {
      if (i + 1 >= arguments.size()) {
        throw UsageError(std::string(flag) + ": missing value");
      }
      return arguments[++i];
    };
    if (flag == "--object") {
      run.object = value();
    } else if (flag == "--config") {
      run.config_path = value();
    } else if (flag == "--approach-from") {
      run.approach_from = parse_direction(value());
    } else if (flag == "--seed") {
      const char* text = value();
      char* end = nullptr;
      const unsigned long long seed = std::strtoull(text, &end, 10);
      if (end == text || *end != '\0' || text[0] == '-') {
        throw UsageError(std::string("--seed: expected a non-negative integer, got '") + text +
                         "'");
      }
      run.seed = seed;
    } else if (flag == "--report") {
      run.report_path = value();
    } else if (flag == "--replay") {
      run.replay_path = value();
    } else if (flag == "--export-scene") {
      run.export_scene_path = value();
    } else if (flag == "--realtime") {
      run.realtime = true;
    } else if (flag == "--quiet") {
      run.quiet = true;
    } else if (!flag.empty() && flag[0] == '-') {
      throw UsageError("unknown option '" + std::string(flag) + "'");
    } else if (run.scenario_path.empty()) {
      run.scenario_path = flag;
    } else {
      throw UsageError("more than one scenario file ('" + run.scenario_path + "', '" +
                       std::string(flag) + "')");
    }
  }
  return run;
}

int run_command(std::span<char*> arguments) {
  RunArguments run;
  sim::Scenario scenario;
  try {
    run = parse_run(arguments);
    scenario = run.scenario_path.empty() ? sim::default_scenario()
                                         : sim::load_scenario_file(run.scenario_path);
  } catch (const UsageError& error) {
    std::fprintf(stderr, "handsim run: %s\n\n", error.what());
    print_usage(stderr);
    return kExitUsage;
  } catch (const sim::ScenarioError& error) {
    std::fprintf(stderr, "handsim run: %s\n", error.what());
    return kExitUsage;
  }
  if (!run.object.empty()) {
    scenario.object = run.object;
  }
  if (run.approach_from) {
    scenario.approaches_from.front() = *run.approach_from;
  }
  if (run.seed) {
    scenario.seed = *run.seed;
  }

  sim::SessionOptions options;
  options.scenario = scenario;
  options.config_path = run.config_path;
  options.thread_allocations = &allocation_counter::thread_allocation_count;
  options.replay_path = run.replay_path;
  options.export_scene_path = run.export_scene_path;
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
  return met ? 0 : kExitFailed;
}

}  // namespace

int main(int argc, char** argv) {
  std::span<char*> arguments(argv, static_cast<std::size_t>(argc));
  if (arguments.size() >= 2) {
    const std::string_view name = arguments[1];
    if (name == "--help" || name == "-h" || name == "help") {
      print_usage(stdout);
      return 0;
    }
    if (name == "run") {
      return run_command(arguments.subspan(2));
    }
    std::fprintf(stderr, "handsim: unknown command '%.*s'\n\n", static_cast<int>(name.size()),
                 name.data());
  }
  print_usage(stderr);
  return kExitUsage;
}
