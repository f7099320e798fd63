// What a session's HTML report shows over time, sampled on the world thread
// every 20 ms (never on the RT cycle): the wrist pose, the measured joint
// angles and the motors' setpoints, the controller's state, the planner's
// solutions the user sees (kept once per solution id), its progress, and the
// bus's traffic; then, after the run, the executed grasp and the RT loop's
// full-rate histograms. Internal to sim_session.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <span>
#include <unordered_map>
#include <vector>

#include "firmware/duration_histogram.hpp"
#include "firmware/lifecycle.hpp"
#include "firmware/telemetry.hpp"
#include "planner/core/pose.hpp"
#include "planner/online/solution_snapshot.hpp"
#include "sim/simulated_hand_rig.hpp"

namespace sim::detail {

// The state row of the report's timeline: the interaction state, or fault
// while the controller's lifecycle is latched in fault.
enum class TimelineState : std::uint8_t { approach, preshape, closing, holding, fault };
inline constexpr std::array<const char*, 5> kTimelineStateNames = {"approach", "preshape",
                                                                   "closing", "holding", "fault"};

// A hand posture with the pose it was at: a frame, a solution, the grasp.
struct RecordedHand {
  planner::Pose X_ObjectHand = planner::Pose::Identity();
  HandPosture posture;
};

struct RecordedSolution {
  std::uint64_t id = 0;
  double epsilon = 0.0;
  RecordedHand pregrasp;
};

struct RecordedSample {
  double t_s = 0.0;
  RecordedHand hand;
  HandPosture setpoints;  // NaN where a DOF has none
  TimelineState state = TimelineState::approach;
  std::uint32_t solution_count = 0;
  std::optional<double> distance_to_grasp_m;
  std::optional<double> best_epsilon;
  std::uint64_t stage2_closings = 0;
  std::uint64_t can_bits = 0;
  // Indices into solutions() of the ghosts shown (-1: none), best first.
  static constexpr std::size_t kGhosts = 4;
  std::array<std::int32_t, kGhosts> ghosts{-1, -1, -1, -1};
};

class SessionRecording {
 public:
  // duration_s: the scenario's, to reserve the samples up front.
  explicit SessionRecording(double duration_s);

  // seen: the planner's solutions as the user sees them now.
  void sample(double t_s, const planner::Pose& X_ObjectHand, const HandPosture& measured,
              const HandPosture& setpoints, const firmware::ControlTelemetry& telemetry,
              firmware::LifecycleState lifecycle, const planner::online::SolutionSnapshot& seen,
              std::uint64_t stage2_closings, std::uint64_t can_bits);
  // The first grasp the user lifted: the hand as it held the object.
  void note_executed(const planner::Pose& X_ObjectHand, const HandPosture& posture);
  void set_cycle_histograms(const firmware::DurationHistogram& wake_latency,
                            const firmware::DurationHistogram& compute);

  std::span<const RecordedSample> samples() const noexcept { return samples_; }
  std::span<const RecordedSolution> solutions() const noexcept { return solutions_; }
  const std::optional<RecordedHand>& executed() const noexcept { return executed_; }
  const firmware::DurationHistogram& wake_latency() const noexcept { return wake_latency_; }
  const firmware::DurationHistogram& compute() const noexcept { return compute_; }

 private:
  std::int32_t solution_index(const planner::online::GraspSolution& solution);

  std::vector<RecordedSample> samples_;
  std::vector<RecordedSolution> solutions_;
  std::unordered_map<std::uint64_t, std::int32_t> index_of_id_;
  std::optional<RecordedHand> executed_;
  firmware::DurationHistogram wake_latency_{1'000};
  firmware::DurationHistogram compute_{100};
};

}  // namespace sim::detail
