// Event codes of the controller's log. The RT path writes only a code and a
// few numbers; log_format.cpp turns them into text on the logger thread.
#pragma once

#include <cstdint>
#include <string_view>

namespace firmware {

enum class LogEvent : std::uint16_t {
  lifecycle_transition,      // args: from state, to state, reason
  lifecycle_refused,         // args: state, requested transition, reason
  interaction_transition,    // args: from, to, solution id
  solution_selected,         // args: solution id, distance, epsilon
  tracker_lost,              // args: silent time s
  tracker_recovered,         // args: silent time s
  close_refused_no_tracker,  // args: -
  planner_stalled,           // args: heartbeat age s
  planner_recovered,         // args: -
  actuator_fault,            // args: health code
  overrun_budget_exceeded,   // args: overruns in window, budget
  command_received,          // args: command code, latency s
  setpoint_rejected,         // args: dof index (non-finite target held)
  actuator_command_failed,   // args: hal::Status code
  log_records_dropped,       // args: lost since the last report, lost in total (logger thread)
  fault_recovered,           // args: the fault's reason code
  recovery_refused,          // args: RecoveryRefusal code
  // After solution_selected: the grasp the hand now pre-shapes for, in the
  // object frame, so that someone reading the log (the HIL's scripted user,
  // an operator) sees what the paper's user sees on the screen.
  selected_grasp_position,  // args: X_ObjectHand translation x, y, z (m)
  selected_grasp_rotation,  // args: X_ObjectHand rotation vector x, y, z (rad)
  selected_grasp_dof,       // args: dof index, pre-grasp rad, closed rad (one record per DOF)
};

// Why a recovery gesture did not re-arm.
enum class RecoveryRefusal : std::uint8_t {
  disabled,
  not_recoverable,  // the fault was the RT set-up's
  actuator_not_answering,
  actuator_bus_fault,
  tracker_silent,
};

constexpr std::string_view to_string(RecoveryRefusal refusal) noexcept {
  switch (refusal) {
    case RecoveryRefusal::disabled:
      return "disabled";
    case RecoveryRefusal::not_recoverable:
      return "not_recoverable";
    case RecoveryRefusal::actuator_not_answering:
      return "actuator_not_answering";
    case RecoveryRefusal::actuator_bus_fault:
      return "actuator_bus_fault";
    case RecoveryRefusal::tracker_silent:
      return "tracker_silent";
  }
  return "unknown";
}

constexpr std::string_view to_string(LogEvent event) noexcept {
  switch (event) {
    case LogEvent::lifecycle_transition:
      return "lifecycle_transition";
    case LogEvent::lifecycle_refused:
      return "lifecycle_refused";
    case LogEvent::interaction_transition:
      return "interaction_transition";
    case LogEvent::solution_selected:
      return "solution_selected";
    case LogEvent::tracker_lost:
      return "tracker_lost";
    case LogEvent::tracker_recovered:
      return "tracker_recovered";
    case LogEvent::close_refused_no_tracker:
      return "close_refused_no_tracker";
    case LogEvent::planner_stalled:
      return "planner_stalled";
    case LogEvent::planner_recovered:
      return "planner_recovered";
    case LogEvent::actuator_fault:
      return "actuator_fault";
    case LogEvent::overrun_budget_exceeded:
      return "overrun_budget_exceeded";
    case LogEvent::command_received:
      return "command_received";
    case LogEvent::setpoint_rejected:
      return "setpoint_rejected";
    case LogEvent::actuator_command_failed:
      return "actuator_command_failed";
    case LogEvent::log_records_dropped:
      return "log_records_dropped";
    case LogEvent::fault_recovered:
      return "fault_recovered";
    case LogEvent::recovery_refused:
      return "recovery_refused";
    case LogEvent::selected_grasp_position:
      return "selected_grasp_position";
    case LogEvent::selected_grasp_rotation:
      return "selected_grasp_rotation";
    case LogEvent::selected_grasp_dof:
      return "selected_grasp_dof";
  }
  return "unknown";
}

}  // namespace firmware
