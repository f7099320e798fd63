// Interaction state machine (paper §3) and the opening-first posture order.
#include "firmware/interaction.hpp"

#include <algorithm>
#include <cmath>

namespace firmware {

void order_opening_first(std::span<const double> setpoint, std::span<const double> desired,
                         const InteractionParams& params, std::span<double> out) noexcept {
  const std::size_t count = std::min(
      {setpoint.size(), desired.size(), out.size(), static_cast<std::size_t>(params.dof_count)});
  const double tolerance = params.order_tolerance_rad;
  auto opens = [&](std::size_t dof) {
    const double open = params.open_posture_rad[dof];
    return std::abs(desired[dof] - open) < std::abs(setpoint[dof] - open) - tolerance;
  };
  bool finger_opening = false;
  bool other_moving = false;
  for (std::size_t dof = 0; dof < count; ++dof) {
    if (params.opens_with_distance[dof]) {
      finger_opening = finger_opening || opens(dof);
    } else {
      other_moving = other_moving || std::abs(desired[dof] - setpoint[dof]) > tolerance;
    }
  }
  for (std::size_t dof = 0; dof < count; ++dof) {
    bool move = false;
    if (finger_opening) {
      move = params.opens_with_distance[dof] && opens(dof);
    } else if (other_moving) {
      move = !params.opens_with_distance[dof];
    } else {
      move = true;
    }
    out[dof] = move ? desired[dof] : setpoint[dof];
  }
}

InteractionStateMachine::InteractionStateMachine(const InteractionParams& params) noexcept
    : params_(params), selector_(params.selection, params.dof_count) {}

double InteractionStateMachine::open_target(std::size_t dof,
                                            std::span<const double> setpoint) const noexcept {
  // DOFs that do not open (the spread) stay where they are.
  return params_.opens_with_distance[dof] || dof >= setpoint.size() ? params_.open_posture_rad[dof]
                                                                    : setpoint[dof];
}

void InteractionStateMachine::fill_open_posture(std::span<const double> setpoint,
                                                HandCommand& command) const noexcept {
  std::array<double, kMaxHandDofs> desired{};
  for (std::size_t dof = 0; dof < params_.dof_count; ++dof) {
    desired[dof] = open_target(dof, setpoint);
  }
  command.kind = HandCommandKind::position;
  order_opening_first(setpoint, {desired.data(), params_.dof_count}, params_,
                      {command.targets_rad.data(), params_.dof_count});
}

void InteractionStateMachine::fill_wished_posture(const planner::online::PostureWish& wish,
                                                  std::span<const double> setpoint,
                                                  HandCommand& command) const noexcept {
  const planner::online::EigengraspBasis& basis = params_.eigengrasps;
  std::array<double, planner::online::kMaxSolutionDofs> wished{};
  planner::online::wished_dofs(wish, basis, wished);
  std::array<double, kMaxHandDofs> desired{};
  for (std::size_t dof = 0; dof < params_.dof_count; ++dof) {
    bool moved_by_wish = false;
    for (std::size_t k = 0; k < basis.eigengrasp_count && dof < basis.dof_count; ++k) {
      moved_by_wish = moved_by_wish || (wish.wishes(k) && basis.direction[k][dof] != 0.0);
    }
    desired[dof] = moved_by_wish ? wished[dof] : open_target(dof, setpoint);
  }
  command.kind = HandCommandKind::position;
  order_opening_first(setpoint, {desired.data(), params_.dof_count}, params_,
                      {command.targets_rad.data(), params_.dof_count});
}

void InteractionStateMachine::fill_preshape(const planner::online::GraspSolution& solution,
                                            double translation_m, std::span<const double> setpoint,
                                            HandCommand& command) const noexcept {
  // The reference's quickOpen(distance / 200 mm): open each finger by that
  // fraction of the way from the pre-grasp back to the open posture.
  const double open_fraction = std::clamp(translation_m / params_.open_distance_m, 0.0, 1.0);
  std::array<double, kMaxHandDofs> desired{};
  for (std::size_t dof = 0; dof < params_.dof_count; ++dof) {
    const double pregrasp = solution.pregrasp_dofs_rad[dof];
    desired[dof] = params_.opens_with_distance[dof]
                       ? pregrasp + open_fraction * (params_.open_posture_rad[dof] - pregrasp)
                       : pregrasp;
  }
  command.kind = HandCommandKind::position;
  order_opening_first(setpoint, {desired.data(), params_.dof_count}, params_,
                      {command.targets_rad.data(), params_.dof_count});
}

InteractionOutputs InteractionStateMachine::step(const InteractionInputs& inputs) noexcept {
  InteractionOutputs outputs;
  HandCommand& command = outputs.command;

  // The user's commands first: they decide the state of this very cycle, so
  // "close" reaches the actuator in the cycle it is read.
  if (inputs.open_requested) {
    state_ = InteractionState::approach;
    selector_.forget();
    opened_at_m_ = inputs.X_ObjectHand
                       ? std::optional<planner::Vector3>(inputs.X_ObjectHand->translation())
                       : std::nullopt;
  }
  if (inputs.close_requested && state_ != InteractionState::closing &&
      state_ != InteractionState::holding) {
    if (!inputs.tracker_ok) {
      outputs.close_refused = true;
    } else {
      state_ = InteractionState::closing;
      closing_since_ns_ = inputs.now_ns;
      command.kind = HandCommandKind::close;
      command.torque_nm = params_.close_torque_nm;
      return outputs;
    }
  }

  switch (state_) {
    case InteractionState::closing: {
      const double closing_s =
          static_cast<double>(inputs.now_ns - closing_since_ns_) / hal::kNanosecondsPerSecond;
      if ((closing_s >= params_.close_settle_s && !inputs.hand_moving) ||
          closing_s >= params_.close_timeout_s) {
        state_ = InteractionState::holding;
        command.kind = HandCommandKind::hold;
      }
      return outputs;
    }
    case InteractionState::holding:
      return outputs;
    case InteractionState::approach:
    case InteractionState::preshape:
      break;
  }

  if (!inputs.tracker_ok || !inputs.X_ObjectHand) {
    // Hold the posture: keep tracking the present setpoint (the envelope
    // brings any motion to rest), pick nothing new.
    command.kind = HandCommandKind::position;
    std::copy(inputs.setpoint_rad.begin(), inputs.setpoint_rad.end(), command.targets_rad.begin());
    return outputs;
  }

  const planner::Pose& X_ObjectHand = *inputs.X_ObjectHand;
  if (opened_at_m_ &&
      (X_ObjectHand.translation() - *opened_at_m_).norm() >= params_.reopen_distance_m) {
    opened_at_m_.reset();
  }
  if (inputs.snapshot != nullptr && !opened_at_m_) {
    outputs.selection = selector_.select(*inputs.snapshot, X_ObjectHand, inputs.position_sigma_m,
                                         inputs.angle_sigma_rad, inputs.posture_wish);
  }
  if (outputs.selection) {
    state_ = InteractionState::preshape;
    // Nearer than the wrist estimate can tell (three standard deviations of
    // its 3-D position) counts as there: a noisy wrist does not shake the
    // fingers between the pre-grasp and a little open.
    const double uncertainty_m = 3.0 * std::sqrt(3.0) * inputs.position_sigma_m;
    fill_preshape(inputs.snapshot->solutions[outputs.selection->index],
                  std::max(0.0, outputs.selection->distance.translation_m - uncertainty_m),
                  inputs.setpoint_rad, command);
  } else {
    state_ = InteractionState::approach;
    const bool wished = inputs.posture_wish != nullptr && inputs.posture_wish->any() &&
                        params_.eigengrasps.dof_count == params_.dof_count && !opened_at_m_;
    if (wished) {
      fill_wished_posture(*inputs.posture_wish, inputs.setpoint_rad, command);
    } else {
      fill_open_posture(inputs.setpoint_rad, command);
    }
  }
  return outputs;
}

}  // namespace firmware
