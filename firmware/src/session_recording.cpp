// The session's samples for the HTML report; see the header.
#include "firmware/session_recording.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace firmware {

namespace {

constexpr double kFinestPeriodS = 0.02;
constexpr float kNoValue = std::numeric_limits<float>::quiet_NaN();

TimelineState timeline_state(InteractionState interaction, LifecycleState lifecycle) noexcept {
  if (lifecycle == LifecycleState::fault) {
    return TimelineState::fault;
  }
  return static_cast<TimelineState>(interaction);
}

}  // namespace

CompactHand CompactHand::of(const planner::Pose& X_ObjectHand,
                            const HandPosture& posture) noexcept {
  CompactHand hand;
  const Eigen::Quaterniond q(X_ObjectHand.rotation());
  const planner::Vector3 p = X_ObjectHand.translation();
  hand.position_m = {static_cast<float>(p.x()), static_cast<float>(p.y()),
                     static_cast<float>(p.z())};
  hand.quaternion_xyzw = {static_cast<float>(q.x()), static_cast<float>(q.y()),
                          static_cast<float>(q.z()), static_cast<float>(q.w())};
  hand.dof_count = static_cast<std::uint8_t>(std::min(posture.dof_count, hand.dofs_rad.size()));
  for (std::size_t d = 0; d < hand.dof_count; ++d) {
    hand.dofs_rad[d] = static_cast<float>(posture.dofs_rad[d]);
    hand.breakaway_at_rad[d] = static_cast<float>(posture.breakaway_at_rad[d]);
  }
  return hand;
}

planner::Pose CompactHand::pose() const noexcept {
  planner::Pose X = planner::Pose::Identity();
  X.linear() = Eigen::Quaterniond(quaternion_xyzw[3], quaternion_xyzw[0], quaternion_xyzw[1],
                                  quaternion_xyzw[2])
                   .normalized()
                   .toRotationMatrix();
  X.translation() = planner::Vector3(position_m[0], position_m[1], position_m[2]);
  return X;
}

HandPosture CompactHand::posture() const noexcept {
  HandPosture posture;
  posture.dof_count = dof_count;
  for (std::size_t d = 0; d < dof_count; ++d) {
    posture.dofs_rad[d] = dofs_rad[d];
    posture.breakaway_at_rad[d] = breakaway_at_rad[d];
  }
  return posture;
}

namespace {

// Even, so that thinning a full recording keeps evenly spaced samples.
std::size_t sample_capacity(double duration_s, double period_s) noexcept {
  const std::size_t wanted =
      duration_s > 0.0 ? static_cast<std::size_t>(duration_s / period_s) + 2 : kMaxReportFrames;
  return wanted + (wanted % 2);
}

}  // namespace

SessionRecording::SessionRecording(double duration_s)
    : period_s_(std::max(kFinestPeriodS,
                         std::max(0.0, duration_s) / static_cast<double>(kMaxReportFrames))),
      // Value-initialised, so every page is touched now.
      samples_(sample_capacity(duration_s, period_s_)),
      solutions_(kMaxSolutions) {}

void SessionRecording::thin_out() noexcept {
  // Samples 0, 2, 4, ... stay: with an even count, the next sample (taken
  // one new period after the last kept) continues the spacing.
  for (std::size_t i = 1; 2 * i < sample_count_; ++i) {
    samples_[i] = samples_[2 * i];
  }
  sample_count_ = (sample_count_ + 1) / 2;
  period_s_ *= 2.0;
}

std::int32_t SessionRecording::solution_index(
    const planner::online::GraspSolution& solution) noexcept {
  // Newest first: the solutions shown now were mostly kept lately. A linear
  // search (at most kMaxSolutions ids, four times a sample) and no map, so
  // that a sample allocates nothing.
  for (std::size_t i = solution_count_; i-- > 0;) {
    if (solutions_[i].id == solution.solution_id) {
      return static_cast<std::int32_t>(i);
    }
  }
  if (solution_count_ == solutions_.size()) {
    ++solutions_not_kept_;
    return -1;
  }
  RecordedSolution& recorded = solutions_[solution_count_];
  recorded.id = solution.solution_id;
  recorded.epsilon = solution.epsilon;
  HandPosture pregrasp;
  pregrasp.dof_count = std::min<std::size_t>(solution.dof_count, pregrasp.dofs_rad.size());
  std::copy_n(solution.pregrasp_dofs_rad.begin(), pregrasp.dof_count, pregrasp.dofs_rad.begin());
  // A pre-shape is open: nothing has broken away (HandPosture's default).
  recorded.pregrasp = CompactHand::of(planner::from_row_major(solution.X_ObjectHand), pregrasp);
  return static_cast<std::int32_t>(solution_count_++);
}

void SessionRecording::sample(double t_s, const planner::Pose& X_ObjectHand,
                              const HandPosture& measured, const HandPosture& setpoints,
                              const ControlTelemetry& telemetry, LifecycleState lifecycle,
                              const planner::online::SolutionSnapshot& seen,
                              std::uint64_t stage2_closings, std::uint64_t can_bits) noexcept {
  if (sample_count_ == samples_.size()) {
    thin_out();
  }
  RecordedSample& s = samples_[sample_count_++];
  s.t_s = static_cast<float>(t_s);
  s.hand = CompactHand::of(X_ObjectHand, measured);
  s.setpoints_rad.fill(kNoValue);
  for (std::size_t d = 0; d < std::min(setpoints.dof_count, s.setpoints_rad.size()); ++d) {
    s.setpoints_rad[d] = static_cast<float>(setpoints.dofs_rad[d]);
  }
  s.state = timeline_state(telemetry.interaction, lifecycle);
  s.solution_count = telemetry.solution_count;
  s.distance_to_grasp_m =
      telemetry.has_selection ? static_cast<float>(telemetry.selected_translation_m) : kNoValue;
  s.best_epsilon = kNoValue;
  s.ghosts.fill(-1);
  const std::size_t count =
      std::min<std::size_t>(seen.solution_count, planner::online::kMaxSolutions);
  for (std::size_t i = 0; i < count; ++i) {
    const auto epsilon = static_cast<float>(seen.solutions[i].epsilon);
    if (std::isfinite(epsilon) && !(s.best_epsilon >= epsilon)) {
      s.best_epsilon = epsilon;  // NaN compares false: the first finite one replaces it
    }
    if (i < RecordedSample::kGhosts) {
      s.ghosts[i] = solution_index(seen.solutions[i]);
    }
  }
  s.stage2_closings = stage2_closings;
  s.can_bits = can_bits;
}

void SessionRecording::note_executed(const planner::Pose& X_ObjectHand,
                                     const HandPosture& posture) noexcept {
  if (!executed_) {
    executed_ = CompactHand::of(X_ObjectHand, posture);
  }
}

void SessionRecording::set_cycle_histograms(const DurationHistogram& wake_latency,
                                            const DurationHistogram& compute) noexcept {
  wake_latency_ = wake_latency;
  compute_ = compute;
}

}  // namespace firmware
