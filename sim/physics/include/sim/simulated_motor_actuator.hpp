// firmware's HandActuator port over the simulated motors of a hand without a
// CAN model (human, DLR, Robonaut): each call becomes the newest MotorCommand,
// feedback is the newest MotorState. RT loop thread only.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <string_view>

#include "firmware/ports/hand_actuator.hpp"
#include "planner/models/hand_model.hpp"
#include "sim/motor_hand_link.hpp"

namespace sim {

class SimulatedMotorActuator final : public firmware::HandActuator {
 public:
  // The motors move `hand`'s DOFs, in its order; hand must outlive this.
  SimulatedMotorActuator(MotorHandLink& link, const planner::models::HandModel& hand) noexcept
      : link_(link), hand_(hand), dof_count_(hand.dof_count()) {}

  std::size_t dof_count() const noexcept override { return dof_count_; }
  std::string_view dof_name(std::size_t dof) const noexcept override {
    return dof < dof_count_ ? std::string_view(hand_.dofs()[dof].name) : std::string_view{};
  }
  // \note real-time safe
  hal::Status set_position_targets(std::span<const double> targets_rad) noexcept override;
  // The simulated motors have no torque model: each DOF closes until one of
  // the links it moves touches the object, so torque_limit_nm is not used.
  // \note real-time safe
  hal::Status close_with_torque_stop(double torque_limit_nm) noexcept override;
  // \note real-time safe
  hal::Status hold() noexcept override;
  // \note real-time safe
  hal::Status stop() noexcept override;
  // \note real-time safe
  hal::Status read_feedback(firmware::HandFeedback& feedback) noexcept override;
  // The in-process motors cannot stop answering or lose a bus.
  firmware::ActuatorHealth health() const noexcept override { return firmware::ActuatorHealth::ok; }

 private:
  hal::Status send(MotorMode mode, std::span<const double> targets_rad) noexcept;

  MotorHandLink& link_;
  const planner::models::HandModel& hand_;
  std::size_t dof_count_;
  std::uint64_t next_sequence_ = 1;
  std::uint64_t last_state_sequence_ = 0;
};

}  // namespace sim
