// The task figures as JSON and as a table; see task_completion.hpp. No wall
// time in the JSON, so the same seed gives the same bytes.
#include <cstdio>
#include <nlohmann/json.hpp>

#include "optional_json.hpp"
#include "sim/task_completion.hpp"

namespace sim {

namespace {

using detail::optional_json;

nlohmann::json figures_json(const TaskFigures& figures) {
  nlohmann::json json;
  json["sessions"] = figures.sessions;
  json["successes"] = figures.successes;
  json["success_rate"] = figures.success_rate;
  json["success_rate_wilson_95"] = {figures.success_interval.low, figures.success_interval.high};
  json["median_time_to_hold_s"] = optional_json(figures.median_time_to_hold_s);
  json["p90_time_to_hold_s"] = optional_json(figures.p90_time_to_hold_s);
  json["retries"] = figures.retries;
  json["mean_retries"] = figures.mean_retries;
  json["slips"] = figures.slips;
  return json;
}

std::vector<TaskOutcome> of_object(const TaskRun& run, const std::string& object) {
  std::vector<TaskOutcome> outcomes;
  for (const TaskOutcome& outcome : run.outcomes) {
    if (outcome.object == object) {
      outcomes.push_back(outcome);
    }
  }
  return outcomes;
}

std::string seconds_text(const std::optional<double>& value) {
  char text[32];
  if (!value) {
    return "> 30 s";  // the quantile falls on a failed session
  }
  std::snprintf(text, sizeof text, "%.2f s", *value);
  return text;
}

std::string row(const std::string& name, const TaskFigures& figures) {
  char text[200];
  std::snprintf(text, sizeof text, "%-9s %8u %6u/%-3u %4.2f [%4.2f, %4.2f] %9s %9s %5u (%4.2f)\n",
                name.c_str(), figures.sessions, figures.successes, figures.sessions,
                figures.success_rate, figures.success_interval.low, figures.success_interval.high,
                seconds_text(figures.median_time_to_hold_s).c_str(),
                seconds_text(figures.p90_time_to_hold_s).c_str(), figures.retries,
                figures.mean_retries);
  return text;
}

}  // namespace

std::string tasks_json(const TaskRun& run) {
  nlohmann::json json = figures_json(task_figures(run.outcomes));
  json["hand"] = "barrett";
  json["mode"] = "lockstep";
  json["input"] = to_string(run.conditions.input);
  json["posture_channel"] = run.conditions.posture_channel;
  json["sessions_per_object"] = run.sessions_per_object;
  json["seed"] = run.seed;
  json["limit_s"] = kTaskLimit_s;
  nlohmann::json objects = nlohmann::json::object();
  for (const std::string& object : run.objects) {
    objects[object] = figures_json(task_figures(of_object(run, object)));
  }
  json["objects"] = objects;
  nlohmann::json sessions = nlohmann::json::array();
  for (const TaskOutcome& outcome : run.outcomes) {
    sessions.push_back({{"object", outcome.object},
                        {"seed", outcome.seed},
                        {"time_to_hold_s", optional_json(outcome.time_to_hold_s)},
                        {"retries", outcome.retries},
                        {"slips", outcome.slips}});
  }
  json["sessions_run"] = sessions;
  return json.dump(2) + "\n";
}

std::string tasks_table(const TaskRun& run) {
  char head[200];
  std::snprintf(head, sizeof head,
                "handsim tasks: barrett hand, input %s%s, %u sessions per object, seed %llu, "
                "lockstep\n",
                to_string(run.conditions.input),
                run.conditions.posture_channel ? ", posture channel" : "", run.sessions_per_object,
                static_cast<unsigned long long>(run.seed));
  std::string text = head;
  text += "object    sessions  held<=30s  rate [Wilson 95%]    median       p90 retries (mean)\n";
  for (const std::string& object : run.objects) {
    text += row(object, task_figures(of_object(run, object)));
  }
  text += row("overall", task_figures(run.outcomes));
  char tail[80];
  std::snprintf(tail, sizeof tail, "wall time %.1f s\n", run.wall_s);
  return text + tail;
}

}  // namespace sim
