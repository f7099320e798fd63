// `handsim tasks`: its command line, the sessions, the output; see the header.
#include "tasks_command.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <exception>
#include <string>
#include <vector>

#include "cli/validators.hpp"
#include "planner/models/object_set.hpp"
#include "sim/session_runner.hpp"
#include "sim/task_completion.hpp"

namespace handsim {

namespace {

constexpr const char* kDescription =
    "Task completion with a simulated user (issue 16 §3): runs N lockstep sessions per\n"
    "object (default the paper's example set: flask, mug, book, bottle, airplane, glass)\n"
    "with the Barrett hand and a user who reaches like a person (minimum-jerk reaches\n"
    "from a random start 30-50 cm away, noisy, correcting toward the pre-shape shown,\n"
    "closing at the grasp or after a timeout, lifting, and reaching again from a new\n"
    "direction when the grasp slips in the lift test). Prints per object and overall\n"
    "the median and p90 time from the start of the reach to a held grasp, the success\n"
    "rate within 30 s (Wilson 95 % interval) and the retries. Deterministic: the same\n"
    "arguments give the same figures.";

constexpr std::uint64_t kMaxSessions = 999;  // task_seed keeps 1000 seeds per object

struct TasksArguments {
  std::uint32_t sessions = 10;
  std::vector<std::string> objects;
  sim::TaskConditions conditions;
  std::uint64_t seed = 1;
  bool json = false;
  bool quiet = false;
};

bool is_builtin(const std::string& name) {
  const auto known = planner::models::builtin_objects();
  return std::any_of(
      known.begin(), known.end(),
      [&](const planner::models::BuiltinObjectInfo& info) { return info.name == name; });
}

std::vector<std::string> split(const std::string& text) {
  std::vector<std::string> parts;
  std::size_t start = 0;
  for (;;) {
    const std::size_t comma = text.find(',', start);
    parts.push_back(text.substr(start, comma - start));
    if (comma == std::string::npos) {
      return parts;
    }
    start = comma + 1;
  }
}

std::optional<int> parse(std::span<const std::string_view> arguments, TasksArguments& tasks,
                         cli::Streams streams) {
  cli::CommandLine command_line("handsim tasks", kDescription);
  CLI::App& app = command_line.app();
  app.add_option("--sessions", tasks.sessions, "sessions per object (default 10)")
      ->type_name("N")
      ->transform(cli::whole_number(1, kMaxSessions));
  app.add_option_function<std::string>(
         "--objects", [&tasks](const std::string& text) { tasks.objects = split(text); },
         "built-in objects (default: the paper's six)")
      ->type_name("a,b,...")
      ->check(
          cli::text_check("built-in object names separated by commas", [](const std::string& text) {
            const std::vector<std::string> names = split(text);
            return std::all_of(names.begin(), names.end(), is_builtin);
          }));
  cli::add_choice(app, "--input", tasks.conditions.input,
                  {{"clean", sim::TaskInput::clean},
                   {"noise", sim::TaskInput::noise},
                   {"dropouts", sim::TaskInput::dropouts},
                   {"lag", sim::TaskInput::lag}},
                  "the wrist input (issue 16 §2's imperfections;\ndefault clean)");
  app.add_flag("--posture-channel", tasks.conditions.posture_channel,
               "the user also asks for a posture on a noisy channel\n(a random wish per session)");
  app.add_option("--seed", tasks.seed, "base seed of the sessions (default 1)")
      ->type_name("S")
      ->transform(cli::whole_number(0, 1'000'000'000'000ULL));
  app.add_flag("--json", tasks.json, "the figures as JSON");
  app.add_flag("--quiet", tasks.quiet, "no line per session on stderr");
  if (std::optional<int> exit_code = command_line.parse(arguments, streams)) {
    return exit_code;
  }
  if (tasks.objects.empty()) {
    tasks.objects.assign(sim::kPaperObjects.begin(), sim::kPaperObjects.end());
  }
  std::vector<std::string> seen;
  for (const std::string& object : tasks.objects) {
    if (std::find(seen.begin(), seen.end(), object) != seen.end()) {
      return command_line.usage_error("--objects: '" + object + "' given twice", streams);
    }
    seen.push_back(object);
  }
  return std::nullopt;
}

// The object's place for its seeds: its index in the paper's set, else
// after the set in the order given.
std::size_t seed_index(const std::vector<std::string>& objects, std::size_t position) {
  const auto paper =
      std::find(sim::kPaperObjects.begin(), sim::kPaperObjects.end(), objects[position]);
  if (paper != sim::kPaperObjects.end()) {
    return static_cast<std::size_t>(paper - sim::kPaperObjects.begin());
  }
  return sim::kPaperObjects.size() + position;
}

}  // namespace

int run_tasks_command(std::span<const std::string_view> arguments, cli::Streams streams) {
  TasksArguments tasks;
  if (const std::optional<int> exit_code = parse(arguments, tasks, streams)) {
    return *exit_code;
  }
  const auto wall_start = std::chrono::steady_clock::now();
  sim::TaskRun run;
  run.objects = tasks.objects;
  run.sessions_per_object = tasks.sessions;
  run.seed = tasks.seed;
  run.conditions = tasks.conditions;
  for (std::size_t position = 0; position < tasks.objects.size(); ++position) {
    const std::string& object = tasks.objects[position];
    for (std::uint32_t session = 0; session < tasks.sessions; ++session) {
      sim::SessionOptions options;
      options.scenario = sim::task_scenario(
          object, sim::task_seed(tasks.seed, seed_index(tasks.objects, position), session),
          tasks.conditions);
      sim::TaskOutcome outcome;
      try {
        outcome = sim::task_outcome(sim::run_lockstep_session(options));
      } catch (const std::exception& error) {
        std::fprintf(streams.err, "handsim tasks: %s\n", error.what());
        return cli::kExitUsage;
      }
      outcome.object = object;  // the name asked for, not the configuration's mesh text
      if (!tasks.quiet) {
        std::fprintf(streams.err, "%s seed %llu: %s, %u retries, %u slips (%.1f s wall)\n",
                     object.c_str(), static_cast<unsigned long long>(outcome.seed),
                     outcome.time_to_hold_s
                         ? ("held at " + std::to_string(*outcome.time_to_hold_s) + " s").c_str()
                         : "not held",
                     outcome.retries, outcome.slips, outcome.wall_s);
      }
      run.outcomes.push_back(outcome);
    }
  }
  run.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  const std::string text = tasks.json ? sim::tasks_json(run) : sim::tasks_table(run);
  std::fputs(text.c_str(), streams.out);
  return cli::kExitOk;
}

}  // namespace handsim
