// HandActuator over the Barrett driver's RT API (drivers::barrett::HandLink on
// a hal::CanBus). Every frame goes through the link, so its counters (send
// failures) see them all. DOFs: spread, f1, f2, f3 (the pucks spread, F1..F3).
// The hand must have been brought up and homed (HandSetup) and its pucks'
// TSTOP set for streaming before the loop arms; that is the composition
// root's job, at configuration time.
#pragma once

#include <array>
#include <cstdint>
#include <span>
#include <string_view>

#include "drivers/barrett/conversions.hpp"
#include "drivers/barrett/hand_link.hpp"
#include "drivers/barrett/properties.hpp"
#include "firmware/ports/hand_actuator.hpp"

namespace firmware {

struct BarrettActuatorConfig {
  drivers::barrett::JointConversion conversion{};
  // A close counts as finished once no joint moved more than this between
  // feedbacks (0.05 rad/s at 500 Hz) for still_feedbacks feedbacks in a row
  // (50 ms): slow enough to catch the start of a trapezoidal close.
  double moving_threshold_rad = 1e-4;
  std::uint32_t still_feedbacks = 25;
  // TSTOP (ms of stall before a puck stops its move) for the close; streamed
  // PID positions need TSTOP = 0, so it is written back when streaming resumes.
  std::int32_t close_stall_time_ms = 250;
};

class BarrettHandActuator final : public HandActuator {
 public:
  static constexpr std::size_t kDofCount = 4;
  // The DOF names of the planner's Barrett model (models/hands/barrett).
  static constexpr std::array<std::string_view, kDofCount> kDofNames{"spread", "f1", "f2", "f3"};

  BarrettHandActuator(drivers::barrett::HandLink& link,
                      const BarrettActuatorConfig& config) noexcept;

  std::size_t dof_count() const noexcept override { return kDofCount; }
  std::string_view dof_name(std::size_t dof) const noexcept override {
    return dof < kDofCount ? kDofNames[dof] : std::string_view{};
  }
  // Switches the pucks to PID once (TSTOP 0 first), then SET P to each.
  hal::Status set_position_targets(std::span<const double> targets_rad) noexcept override;
  // MT = the finger torque limit, TSTOP = close_stall_time_ms, then CMD C
  // (close to CT) to F1..F3: each puck closes until it stalls, the
  // TorqueSwitch adapting the fingertip.
  hal::Status close_with_torque_stop(double torque_limit_nm) noexcept override;
  hal::Status hold() noexcept override;
  hal::Status stop() noexcept override;
  // Drains the bus, updates health, and asks for the next positions.
  hal::Status read_feedback(HandFeedback& feedback) noexcept override;
  ActuatorHealth health() const noexcept override { return health_; }

 private:
  hal::Status set_on_pucks(drivers::barrett::Property property, std::int32_t value,
                           bool include_spread) noexcept;

  drivers::barrett::HandLink& link_;
  BarrettActuatorConfig config_;
  bool in_pid_mode_ = false;
  ActuatorHealth health_ = ActuatorHealth::ok;
  std::uint64_t position_replies_seen_ = 0;
  std::array<double, kDofCount> previous_rad_{};
  bool have_previous_ = false;
  std::uint32_t still_count_ = 0;
};

}  // namespace firmware
