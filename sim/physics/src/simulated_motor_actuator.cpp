// Actuator calls as motor commands; see the header.
#include "sim/simulated_motor_actuator.hpp"

#include <algorithm>

namespace sim {

hal::Status SimulatedMotorActuator::send(MotorMode mode,
                                         std::span<const double> targets_rad) noexcept {
  MotorCommand& command = link_.commands.writer_slot();
  command.mode = mode;
  command.dof_count = static_cast<std::uint32_t>(dof_count_);
  std::copy(targets_rad.begin(), targets_rad.end(), command.targets_rad.begin());
  command.sequence = next_sequence_++;
  link_.commands.publish();
  return hal::Status::ok;
}

hal::Status SimulatedMotorActuator::set_position_targets(
    std::span<const double> targets_rad) noexcept {
  if (targets_rad.size() != dof_count_) {
    return hal::Status::invalid_argument;
  }
  return send(MotorMode::position, targets_rad);
}

hal::Status SimulatedMotorActuator::close_with_torque_stop(double /*torque_limit_nm*/) noexcept {
  return send(MotorMode::close, {});
}

hal::Status SimulatedMotorActuator::hold() noexcept {
  return send(MotorMode::hold, {});
}

hal::Status SimulatedMotorActuator::stop() noexcept {
  return send(MotorMode::idle, {});
}

hal::Status SimulatedMotorActuator::read_feedback(firmware::HandFeedback& feedback) noexcept {
  const MotorState* state = link_.state.read();
  if (state == nullptr || state->sequence == last_state_sequence_) {
    return hal::Status::would_block;
  }
  last_state_sequence_ = state->sequence;
  feedback.dof_count = state->dof_count;
  feedback.position_rad = state->position_rad;
  feedback.moving = state->moving;
  feedback.time_ns = state->time_ns;
  return hal::Status::ok;
}

}  // namespace sim
