// Task completion with a simulated user (issue 16 §3, the paper's §4
// measure): the session of one task (Barrett hand, one object of the
// paper's example set, the minimum_jerk user, lockstep), the wrist-input
// imperfections of §2 it can run under, and the figures over many sessions:
// time from the start of the reach to a held grasp, success within the
// limit, retries. `handsim tasks` runs them (sim/handsim/tasks_command.cpp).
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "sim/scenario.hpp"
#include "sim/session_result.hpp"

namespace sim {

// The paper's example set (its Figure 2), built-in objects of planner/models.
inline constexpr std::array<std::string_view, 6> kPaperObjects{"flask",  "mug",      "book",
                                                               "bottle", "airplane", "glass"};
// A task succeeds when the grasp is held within this long of the reach's start.
inline constexpr double kTaskLimit_s = 30.0;

// The imperfections of §2, at the figures (the scenario keys of
// models/scenarios/input_*.yaml).
enum class TaskInput : std::uint8_t {
  clean,
  noise,     // tracker 10 mm and 3 deg per axis
  dropouts,  // 2 dropouts/s, up to 0.2 s each
  lag,       // the arm a second-order lag, 1.5 Hz, damping 0.4
};
const char* to_string(TaskInput input) noexcept;

struct TaskConditions {
  TaskInput input = TaskInput::clean;
  // Issue 16 §1's posture channel (`handsim tasks --posture-channel`): the
  // user asks for a posture on a noisy channel (sigma 0.05), its value drawn
  // per session uniformly in [0, 1] (channel 0, the Barrett's grasp type
  // from power to pinch: handctl.yaml).
  bool posture_channel = false;
};

// Session `session` (0-based) on `object` with base seed `seed`: the seed of
// the session is seed + 1000 * the object's place in kPaperObjects (or 6
// and on for others, in the order given) + session, so one object's
// sessions are the same whichever others run with it.
std::uint64_t task_seed(std::uint64_t seed, std::size_t object_index,
                        std::uint32_t session) noexcept;
Scenario task_scenario(std::string_view object, std::uint64_t session_seed,
                       const TaskConditions& conditions);

// What one session gives the figures.
struct TaskOutcome {
  std::string object;
  std::uint64_t seed = 0;
  std::optional<double> time_to_hold_s;  // unset: no grasp held in the session
  std::uint32_t retries = 0;
  std::uint32_t slips = 0;
  double wall_s = 0.0;
  bool succeeded() const noexcept { return time_to_hold_s && *time_to_hold_s <= kTaskLimit_s; }
};
TaskOutcome task_outcome(const SessionResult& result);

struct WilsonInterval {
  double low = 0.0;
  double high = 1.0;
};
// The Wilson score interval (95 % for z = 1.96) of successes in trials.
WilsonInterval wilson_interval(std::uint32_t successes, std::uint32_t trials,
                               double z = 1.96) noexcept;

// The nearest-rank quantile (fraction in (0, 1]) of the times to hold, a
// session that did not succeed counting as longer than any: unset when the
// quantile falls on one of those (more than 1 - fraction of them failed).
std::optional<double> time_to_hold_quantile(std::span<const TaskOutcome> outcomes, double fraction);

struct TaskFigures {
  std::uint32_t sessions = 0;
  std::uint32_t successes = 0;
  double success_rate = 0.0;
  WilsonInterval success_interval;
  std::optional<double> median_time_to_hold_s;
  std::optional<double> p90_time_to_hold_s;
  std::uint32_t retries = 0;  // total
  double mean_retries = 0.0;
  std::uint32_t slips = 0;
};
TaskFigures task_figures(std::span<const TaskOutcome> outcomes);

// The report: per object (in the order run) and overall.
struct TaskRun {
  std::vector<std::string> objects;
  std::uint32_t sessions_per_object = 0;
  std::uint64_t seed = 0;
  TaskConditions conditions;
  std::vector<TaskOutcome> outcomes;
  double wall_s = 0.0;
};
std::string tasks_json(const TaskRun& run);
std::string tasks_table(const TaskRun& run);

}  // namespace sim
