// The session's samples for the HTML report; see the header.
#include "session_recording.hpp"

#include <algorithm>
#include <cmath>

#include "planner/core/pose.hpp"

namespace sim::detail {

namespace {

constexpr double kSamplePeriodS = 0.02;

TimelineState timeline_state(firmware::InteractionState interaction,
                             firmware::LifecycleState lifecycle) noexcept {
  if (lifecycle == firmware::LifecycleState::fault) {
    return TimelineState::fault;
  }
  return static_cast<TimelineState>(interaction);
}

}  // namespace

SessionRecording::SessionRecording(double duration_s) {
  samples_.reserve(static_cast<std::size_t>(std::max(0.0, duration_s) / kSamplePeriodS) + 2);
}

std::int32_t SessionRecording::solution_index(const planner::online::GraspSolution& solution) {
  if (const auto found = index_of_id_.find(solution.solution_id); found != index_of_id_.end()) {
    return found->second;
  }
  RecordedSolution recorded;
  recorded.id = solution.solution_id;
  recorded.epsilon = solution.epsilon;
  recorded.pregrasp.X_ObjectHand = planner::from_row_major(solution.X_ObjectHand);
  recorded.pregrasp.posture.dof_count =
      std::min<std::size_t>(solution.dof_count, recorded.pregrasp.posture.dofs_rad.size());
  std::copy_n(solution.pregrasp_dofs_rad.begin(), recorded.pregrasp.posture.dof_count,
              recorded.pregrasp.posture.dofs_rad.begin());
  // A pre-shape is open: nothing has broken away.
  recorded.pregrasp.posture.breakaway_at_rad.fill(std::nan(""));
  const auto index = static_cast<std::int32_t>(solutions_.size());
  solutions_.push_back(recorded);
  index_of_id_.emplace(solution.solution_id, index);
  return index;
}

void SessionRecording::sample(double t_s, const planner::Pose& X_ObjectHand,
                              const HandPosture& measured, const HandPosture& setpoints,
                              const firmware::ControlTelemetry& telemetry,
                              firmware::LifecycleState lifecycle,
                              const planner::online::SolutionSnapshot& seen,
                              std::uint64_t stage2_closings, std::uint64_t can_bits) {
  RecordedSample s;
  s.t_s = t_s;
  s.hand = {X_ObjectHand, measured};
  s.setpoints = setpoints;
  s.state = timeline_state(telemetry.interaction, lifecycle);
  s.solution_count = telemetry.solution_count;
  if (telemetry.has_selection) {
    s.distance_to_grasp_m = telemetry.selected_translation_m;
  }
  const std::size_t count =
      std::min<std::size_t>(seen.solution_count, planner::online::kMaxSolutions);
  for (std::size_t i = 0; i < count; ++i) {
    const double epsilon = seen.solutions[i].epsilon;
    if (std::isfinite(epsilon)) {
      s.best_epsilon = std::max(s.best_epsilon.value_or(epsilon), epsilon);
    }
    if (i < RecordedSample::kGhosts) {
      s.ghosts[i] = solution_index(seen.solutions[i]);
    }
  }
  s.stage2_closings = stage2_closings;
  s.can_bits = can_bits;
  samples_.push_back(s);
}

void SessionRecording::note_executed(const planner::Pose& X_ObjectHand,
                                     const HandPosture& posture) {
  if (!executed_) {
    executed_ = RecordedHand{X_ObjectHand, posture};
  }
}

void SessionRecording::set_cycle_histograms(const firmware::DurationHistogram& wake_latency,
                                            const firmware::DurationHistogram& compute) {
  wake_latency_ = wake_latency;
  compute_ = compute;
}

}  // namespace sim::detail
