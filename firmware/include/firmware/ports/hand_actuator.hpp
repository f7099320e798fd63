// Port to the hand's motors, as the RT loop sees them. Implemented by adapters
// over the drivers (BarrettHandActuator) and by test doubles; every method is
// called from the RT loop only.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <span>
#include <string_view>

#include "firmware/hand_limits.hpp"
#include "hal/clock.hpp"
#include "hal/status.hpp"

namespace firmware {

enum class ActuatorHealth : std::uint8_t {
  ok,
  not_answering,  // a motor stopped answering within its deadline
  bus_fault,      // the bus went error-passive or bus-off
};

struct HandFeedback {
  std::uint32_t dof_count = 0;
  std::array<double, kMaxHandDofs> position_rad{};
  bool moving = false;  // any motor still executing a motion (a close in progress)
  hal::TimeNs time_ns = 0;
};

class HandActuator {
 public:
  virtual ~HandActuator() = default;

  // Configuration time: DOFs in the order targets and feedback use, and the
  // name of each (bring-up checks them against hand.dofs and the hand model).
  virtual std::size_t dof_count() const noexcept = 0;
  virtual std::string_view dof_name(std::size_t dof) const noexcept = 0;

  // Position targets for every DOF (targets_rad.size() == dof_count()).
  // \note real-time safe
  virtual hal::Status set_position_targets(std::span<const double> targets_rad) noexcept = 0;

  // The hand's own closing behaviour: close every finger until each stalls
  // against the object or its torque reaches torque_limit_nm (Barrett: close
  // with torque stop, so the TorqueSwitch adapts the distal links).
  // \note real-time safe
  virtual hal::Status close_with_torque_stop(double torque_limit_nm) noexcept = 0;

  // Keep the present posture actively.
  // \note real-time safe
  virtual hal::Status hold() noexcept = 0;

  // Stop every motor (motors idle or braked): the safe state after a fault.
  // \note real-time safe
  virtual hal::Status stop() noexcept = 0;

  // Processes what the motors sent since the last call; fills the newest
  // feedback. would_block when nothing new arrived.
  // \note real-time safe
  virtual hal::Status read_feedback(HandFeedback& feedback) noexcept = 0;

  // \note real-time safe
  virtual ActuatorHealth health() const noexcept = 0;
};

}  // namespace firmware
