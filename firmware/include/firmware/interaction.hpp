// The interaction state machine of paper §3:
//   approach  - no usable solution: fingers open (the configured open posture);
//   preshape  - follow the selected solution's pre-grasp, opened by a fraction
//               growing with the wrist-to-solution distance (the reference's
//               distance / 200 mm), in opening-first order;
//   closing   - after the user's "close": the hand's own close with torque stop;
//   holding   - the close has finished; hold until "open".
// With a posture wish (the user's posture channels) the approach posture
// is the wished one, and the selection weighs the wish.
// "open" returns to approach (open posture). Pre-shaping resumes only once
// the wrist has moved reopen_distance_m from where "open" was given, so the
// fingers do not close straight back onto the object just released.
// While the tracker is silent the posture is held and "close" is refused.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <span>
#include <string_view>

#include "firmware/hand_command.hpp"
#include "firmware/interaction_state.hpp"
#include "firmware/solution_selection.hpp"
#include "hal/clock.hpp"
#include "planner/core/pose.hpp"
#include "planner/online/posture_wish.hpp"
#include "planner/online/solution_snapshot.hpp"

namespace firmware {

struct InteractionParams {
  std::uint32_t dof_count = 0;
  std::array<double, kMaxHandDofs> open_posture_rad{};
  // Fingers open with distance and move first when opening; the others (the
  // Barrett spread) keep the solution's value and move only between phases.
  std::array<bool, kMaxHandDofs> opens_with_distance{};
  double open_distance_m = 0.200;  // fully open at this wrist-to-solution distance
  double order_tolerance_rad = 0.02;
  double close_torque_nm = 0.0;
  double close_settle_s = 0.1;   // a close counts as finished once not moving after this
  double close_timeout_s = 3.0;  // ... or at the latest after this
  double reopen_distance_m = 0.05;
  SelectionParams selection;
  // The hand's eigengrasps (from the planner's hand model; empty: none).
  // With a posture wish and no solution to follow, the fingers take the
  // wished posture instead of the open one (issue 16 §1).
  planner::online::EigengraspBasis eigengrasps{};
};

struct InteractionInputs {
  hal::TimeNs now_ns = 0;
  std::optional<planner::Pose> X_ObjectHand;  // hand pose from the newest wrist pose
  // Its uncertainty (the wrist filter's, per axis): widens the selection's hysteresis.
  double position_sigma_m = 0.0;
  double angle_sigma_rad = 0.0;
  bool tracker_ok = false;  // not silent beyond the watchdog time
  const planner::online::SolutionSnapshot* snapshot = nullptr;  // newest, may be null
  bool close_requested = false;  // at most one of the two: the later command wins
  bool open_requested = false;
  bool hand_moving = false;              // from the actuator feedback
  std::span<const double> setpoint_rad;  // the envelope's present setpoint
  // The user's posture wish (posture_channel.hpp), or nullptr / none.
  const planner::online::PostureWish* posture_wish = nullptr;
};

struct InteractionOutputs {
  HandCommand command;
  std::optional<Selection> selection;  // the solution followed this cycle
  bool close_refused = false;          // "close" ignored: tracker silent
};

class InteractionStateMachine {
 public:
  explicit InteractionStateMachine(const InteractionParams& params) noexcept;

  // One cycle. \note real-time safe
  InteractionOutputs step(const InteractionInputs& inputs) noexcept;

  InteractionState state() const noexcept { return state_; }
  // Planner solutions not followed because they were unusable (see
  // solution_is_usable), once per snapshot.
  std::uint64_t rejected_solutions() const noexcept { return selector_.rejected_solutions(); }

 private:
  // The open posture's target for one DOF.
  double open_target(std::size_t dof, std::span<const double> setpoint) const noexcept;
  void fill_open_posture(std::span<const double> setpoint, HandCommand& command) const noexcept;
  // The wished posture on the DOFs the wished eigengrasps move; the open
  // posture's rule on the others.
  void fill_wished_posture(const planner::online::PostureWish& wish,
                           std::span<const double> setpoint, HandCommand& command) const noexcept;
  void fill_preshape(const planner::online::GraspSolution& solution, double translation_m,
                     std::span<const double> setpoint, HandCommand& command) const noexcept;

  InteractionParams params_;
  SolutionSelector selector_;
  InteractionState state_ = InteractionState::approach;
  hal::TimeNs closing_since_ns_ = 0;
  std::optional<planner::Vector3> opened_at_m_;  // wrist position at the last "open"
};

// Opening-first order: while any finger still has to open, only opening
// fingers move; then the other DOFs (spread); then closing fingers. Writes the
// targets for this cycle into out (a posture order, not a collision check).
// \note real-time safe
void order_opening_first(std::span<const double> setpoint, std::span<const double> desired,
                         const InteractionParams& params, std::span<double> out) noexcept;

}  // namespace firmware
