// The simulated motors of a hand without a CAN model (human, DLR, Robonaut):
// each DOF is driven directly. Position targets are tracked at a per-DOF
// speed; "close" moves every DOF with a closing velocity in the hand model at
// that velocity until one of the links it moves touches the object or its
// support (DofContactPhysics), where it stops, as the planner's closing check
// and the Barrett's stall-on-contact do. A DOF never moves into a contact in
// its closing direction; opening is always free. Steps on one thread (the
// lockstep runner's, or realtime's device thread); talks to the RT loop only
// through the MotorHandLink.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "planner/models/hand_model.hpp"
#include "sim/dof_contact_physics.hpp"
#include "sim/motor_hand_link.hpp"
#include "sim/stepped_device.hpp"

namespace sim {

class SimulatedMotorHand final : public SteppedDevice {
 public:
  // tracking_speed_rad_per_s: one per DOF (> 0); start_rad: the posture at
  // power-up, inside the limits.
  SimulatedMotorHand(const planner::models::HandModel& hand, DofContactPhysics& physics,
                     MotorHandLink& link, std::span<const double> tracking_speed_rad_per_s,
                     std::span<const double> start_rad);

  // \note allocation-free
  void step(hal::TimeNs now_ns) noexcept override;

  std::span<const double> dofs_rad() const noexcept { return dofs_rad_; }
  MotorMode mode() const noexcept { return command_.mode; }
  // The command being carried out (targets_rad in position mode).
  const MotorCommand& command() const noexcept { return command_; }
  // DOFs stopped because their links touch, since the newest close began.
  std::uint32_t dofs_stopped_on_contact() const noexcept;

 private:
  // Moves the DOFs by the step, then undoes the moves in the closing
  // direction of every DOF whose links ended up touching.
  void advance(double dt_s) noexcept;

  const planner::models::HandModel& hand_;
  DofContactPhysics& physics_;
  MotorHandLink& link_;
  std::vector<double> speed_rad_per_s_;
  std::vector<double> dofs_rad_;
  std::vector<double> previous_rad_;
  std::vector<bool> stopped_on_contact_;
  MotorCommand command_{};
  bool moving_ = false;
  hal::TimeNs last_step_ns_ = -1;
  std::uint64_t state_sequence_ = 0;
};

}  // namespace sim
