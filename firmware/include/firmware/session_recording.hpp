// What a session's HTML report shows over time (handsim's and handctl's),
// sampled off the RT cycle (handsim's world thread, handctl's main thread)
// every 20 ms, or more sparsely for sessions longer than kMaxReportFrames x
// 20 ms; a run of unknown length starts at 20 ms and, whenever the samples
// are full, keeps every other one and samples half as often, so the whole
// run is always covered by at most kMaxReportFrames frames: the wrist pose,
// the measured joint angles
// and the motors' setpoints, the controller's state, the planner's solutions
// the user sees (kept once per solution id), its progress, and the bus's
// traffic; then, after the run, the executed grasp and the RT loop's
// full-rate histograms.
//
// Memory: every sample and solution slot is allocated and touched when the
// recording is made, in single precision, and sample() allocates nothing,
// so a long session's resident memory does not grow with it (the soak's
// flat-memory check holds with --html): about 260 B a sample, 180 B a
// solution.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <span>
#include <vector>

#include "firmware/duration_histogram.hpp"
#include "firmware/hand_limits.hpp"
#include "firmware/hand_posture.hpp"
#include "firmware/lifecycle.hpp"
#include "firmware/telemetry.hpp"
#include "planner/core/pose.hpp"
#include "planner/online/solution_snapshot.hpp"

namespace firmware {

// At most this many frames in a report (a 10-minute session is sampled
// every 100 ms).
inline constexpr std::size_t kMaxReportFrames = 6000;

// The state row of the report's timeline: the interaction state, or fault
// while the controller's lifecycle is latched in fault.
enum class TimelineState : std::uint8_t { approach, preshape, closing, holding, fault };
inline constexpr std::array<const char*, 5> kTimelineStateNames = {"approach", "preshape",
                                                                   "closing", "holding", "fault"};

// A hand's pose (translation, unit quaternion xyzw) and DOFs in single
// precision: finer than the report's 0.1 mm. NaN breakaway: engaged.
struct CompactHand {
  std::array<float, 3> position_m{};
  std::array<float, 4> quaternion_xyzw{0.0F, 0.0F, 0.0F, 1.0F};
  std::uint8_t dof_count = 0;
  std::array<float, kMaxHandDofs> dofs_rad{};
  std::array<float, kMaxHandDofs> breakaway_at_rad{};

  static CompactHand of(const planner::Pose& X_ObjectHand, const HandPosture& posture) noexcept;
  planner::Pose pose() const noexcept;
  // The DOFs and breakaway records in double precision.
  HandPosture posture() const noexcept;
};

struct RecordedSolution {
  std::uint64_t id = 0;
  double epsilon = 0.0;
  CompactHand pregrasp;
};

struct RecordedSample {
  float t_s = 0.0F;
  CompactHand hand;
  std::array<float, kMaxHandDofs> setpoints_rad{};  // NaN: none
  TimelineState state = TimelineState::approach;
  std::uint32_t solution_count = 0;
  float distance_to_grasp_m = 0.0F;  // NaN: no grasp selected
  float best_epsilon = 0.0F;         // NaN: no solution
  std::uint64_t stage2_closings = 0;
  std::uint64_t can_bits = 0;
  // Indices into solutions() of the ghosts shown (-1: none), best first.
  static constexpr std::size_t kGhosts = 4;
  std::array<std::int32_t, kGhosts> ghosts{-1, -1, -1, -1};
};

class SessionRecording {
 public:
  // Solutions beyond this many distinct ids are not kept (and not shown as
  // ghosts); solutions_not_kept() counts them.
  static constexpr std::size_t kMaxSolutions = 2048;

  // duration_s: the session's planned length, which sets the sampling period
  // and the number of samples allocated; 0 for a run of unknown length
  // (kMaxReportFrames samples, thinned when full).
  explicit SessionRecording(double duration_s);

  double period_s() const noexcept { return period_s_; }
  // seen: the planner's solutions as the user sees them now. When the
  // samples are full, every other one is dropped and period_s() doubles.
  void sample(double t_s, const planner::Pose& X_ObjectHand, const HandPosture& measured,
              const HandPosture& setpoints, const ControlTelemetry& telemetry,
              LifecycleState lifecycle, const planner::online::SolutionSnapshot& seen,
              std::uint64_t stage2_closings, std::uint64_t can_bits) noexcept;
  // The first grasp the user lifted: the hand as it held the object.
  void note_executed(const planner::Pose& X_ObjectHand, const HandPosture& posture) noexcept;
  void set_cycle_histograms(const DurationHistogram& wake_latency,
                            const DurationHistogram& compute) noexcept;

  std::span<const RecordedSample> samples() const noexcept {
    return {samples_.data(), sample_count_};
  }
  std::span<const RecordedSolution> solutions() const noexcept {
    return {solutions_.data(), solution_count_};
  }
  std::uint64_t solutions_not_kept() const noexcept { return solutions_not_kept_; }
  const std::optional<CompactHand>& executed() const noexcept { return executed_; }
  const DurationHistogram& wake_latency() const noexcept { return wake_latency_; }
  const DurationHistogram& compute() const noexcept { return compute_; }

 private:
  std::int32_t solution_index(const planner::online::GraspSolution& solution) noexcept;
  void thin_out() noexcept;

  double period_s_;
  std::vector<RecordedSample> samples_;
  std::size_t sample_count_ = 0;
  std::vector<RecordedSolution> solutions_;
  std::size_t solution_count_ = 0;
  std::uint64_t solutions_not_kept_ = 0;
  std::optional<CompactHand> executed_;
  DurationHistogram wake_latency_{1'000};
  DurationHistogram compute_{100};
};

}  // namespace firmware
