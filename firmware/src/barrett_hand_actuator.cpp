// Barrett adapter: HandActuator calls -> HandLink frames.
#include "firmware/barrett_hand_actuator.hpp"

#include <algorithm>
#include <cmath>

#include "drivers/barrett/ids.hpp"

namespace firmware {

namespace barrett = drivers::barrett;

BarrettHandActuator::BarrettHandActuator(barrett::HandLink& link,
                                         const BarrettActuatorConfig& config) noexcept
    : link_(link), config_(config) {}

hal::Status BarrettHandActuator::set_position_targets(
    std::span<const double> targets_rad) noexcept {
  if (targets_rad.size() < kDofCount) {
    return hal::Status::invalid_argument;
  }
  if (!in_pid_mode_) {
    set_on_pucks(barrett::Property::tstop, 0, true);
    const hal::Status status = link_.send_group_mode(barrett::Mode::pid);
    if (status != hal::Status::ok) {
      return status;
    }
    in_pid_mode_ = true;
  }
  barrett::HandJointTargets targets;
  targets.spread_rad = targets_rad[0];
  for (std::size_t finger = 0; finger < 3; ++finger) {
    targets.finger_inner_rad[finger] = targets_rad[finger + 1];
  }
  return link_.send_joint_targets(targets);
}

hal::Status BarrettHandActuator::set_on_pucks(barrett::Property property, std::int32_t value,
                                              bool include_spread) noexcept {
  hal::Status result = hal::Status::ok;
  for (const barrett::Puck puck : barrett::kAllPucks) {
    if (puck == barrett::Puck::spread && !include_spread) {
      continue;
    }
    const hal::Status status = link_.send_property(puck, property, value);
    if (status != hal::Status::ok) {
      result = status;
    }
  }
  return result;
}

hal::Status BarrettHandActuator::close_with_torque_stop(double torque_limit_nm) noexcept {
  const std::int32_t max_torque = barrett::puck_torque_from_joint_nm(
      std::max(0.0, torque_limit_nm), config_.conversion.finger_inner_ratio, config_.conversion);
  const hal::Status torque_status = set_on_pucks(barrett::Property::mt, max_torque, false);
  const hal::Status stall_status =
      set_on_pucks(barrett::Property::tstop, config_.close_stall_time_ms, false);
  const hal::Status close_status = set_on_pucks(
      barrett::Property::cmd, static_cast<std::int32_t>(barrett::Command::close), false);
  in_pid_mode_ = false;  // the close runs in the pucks' own trapezoidal mode
  still_count_ = 0;
  if (close_status != hal::Status::ok) {
    return close_status;
  }
  return torque_status != hal::Status::ok ? torque_status : stall_status;
}

hal::Status BarrettHandActuator::hold() noexcept {
  const hal::Status status = link_.send_hold();
  in_pid_mode_ = status == hal::Status::ok;
  return status;
}

hal::Status BarrettHandActuator::stop() noexcept {
  in_pid_mode_ = false;
  return link_.send_stop();
}

hal::Status BarrettHandActuator::read_feedback(HandFeedback& feedback) noexcept {
  link_.poll();
  const barrett::HandFaults faults = link_.check_faults();
  if (faults.bus_off || faults.error_passive) {
    health_ = ActuatorHealth::bus_fault;
  } else if (faults.any()) {
    health_ = ActuatorHealth::not_answering;
  } else {
    health_ = ActuatorHealth::ok;
  }

  const std::uint64_t replies = link_.counters().position_replies;
  const bool fresh = replies != position_replies_seen_;
  position_replies_seen_ = replies;
  bool all_known = true;
  for (const barrett::Puck puck : barrett::kAllPucks) {
    all_known = all_known && link_.feedback(puck).has_position;
  }
  link_.request_positions();  // answered before the next cycle reads
  if (!fresh || !all_known) {
    return hal::Status::would_block;
  }

  const barrett::HandJointState state = link_.joint_state();
  const std::array<double, kDofCount> now_rad{state.spread_rad, state.fingers[0].inner_rad,
                                              state.fingers[1].inner_rad,
                                              state.fingers[2].inner_rad};
  double largest_change_rad = 0.0;
  for (std::size_t dof = 0; dof < kDofCount; ++dof) {
    if (have_previous_) {
      largest_change_rad =
          std::max(largest_change_rad, std::abs(now_rad[dof] - previous_rad_[dof]));
    }
  }
  still_count_ = largest_change_rad > config_.moving_threshold_rad ? 0 : still_count_ + 1;
  previous_rad_ = now_rad;
  have_previous_ = true;

  feedback.dof_count = kDofCount;
  std::copy(now_rad.begin(), now_rad.end(), feedback.position_rad.begin());
  feedback.moving = still_count_ < config_.still_feedbacks;
  feedback.time_ns = link_.feedback(barrett::Puck::f1).position_time_ns;
  return hal::Status::ok;
}

}  // namespace firmware
