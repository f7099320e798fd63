// A task's session and its outcome; see task_completion.hpp.
#include "sim/task_completion.hpp"

#include <algorithm>
#include <random>

namespace sim {

namespace {

// The lift after a hold at the limit still finishes in the session: the
// wait before it (0.3 s) and a 10 cm minimum-jerk lift (0.6 s), with margin.
constexpr double kAfterLimit_s = 2.0;
constexpr double kAngleNoise_rad = 3.0 * 3.14159265358979323846 / 180.0;

}  // namespace

const char* to_string(TaskInput input) noexcept {
  switch (input) {
    case TaskInput::clean:
      return "clean";
    case TaskInput::noise:
      return "noise";
    case TaskInput::dropouts:
      return "dropouts";
    case TaskInput::lag:
      return "lag";
  }
  return "?";
}

std::uint64_t task_seed(std::uint64_t seed, std::size_t object_index,
                        std::uint32_t session) noexcept {
  return seed + 1000U * object_index + session;
}

Scenario task_scenario(std::string_view object, std::uint64_t session_seed,
                       const TaskConditions& conditions) {
  Scenario scenario;
  scenario.name = "task-" + std::string(object) + "-" + to_string(conditions.input);
  scenario.source = "(handsim tasks)";
  scenario.hand = "barrett";
  scenario.object = std::string(object);
  scenario.seed = session_seed;
  scenario.duration_s = kTaskLimit_s + kAfterLimit_s;
  UserBehaviour& user = scenario.user;
  user.reach = ReachStyle::minimum_jerk;
  // A person who sees no pre-shape from one side for 5 s tries another.
  user.approach_timeout_s = 5.0;
  user.lift = true;
  switch (conditions.input) {
    case TaskInput::clean:
      break;
    case TaskInput::noise:
      scenario.tracker.position_noise_m = 0.010;
      scenario.tracker.angle_noise_rad = kAngleNoise_rad;
      break;
    case TaskInput::dropouts:
      scenario.tracker.dropout_rate_hz = 2.0;
      scenario.tracker.max_dropout_s = 0.2;
      break;
    case TaskInput::lag:
      user.arm_lag.natural_frequency_hz = 1.5;
      user.arm_lag.damping_ratio = 0.4;
      break;
  }
  if (conditions.posture_channel) {
    // Its own draw from the session's seed: the user's wish for this grasp.
    std::mt19937_64 wish_random(session_seed ^ 0x9057'C4A7'11F0'0001ULL);
    const double wish = std::uniform_real_distribution<double>(0.0, 1.0)(wish_random);
    PostureChannelScript& channel = scenario.posture_channel.emplace();
    channel.channel_count = 1;
    channel.schedule = {{0.0, wish, 0.0}};
    channel.noise = 0.05;
  }
  return scenario;
}

TaskOutcome task_outcome(const SessionResult& result) {
  TaskOutcome outcome;
  outcome.object = result.object;
  outcome.seed = result.seed;
  outcome.time_to_hold_s = result.time_to_hold_s;
  outcome.retries = result.retries;
  outcome.slips = result.slips;
  outcome.wall_s = result.wall_s;
  return outcome;
}

}  // namespace sim
