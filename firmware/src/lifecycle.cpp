// Lifecycle transitions: compare-and-swap so the RT loop's fault and the
// control thread's commands cannot both win from the same state.
#include "firmware/lifecycle.hpp"

namespace firmware {

std::string_view to_string(LifecycleState state) noexcept {
  switch (state) {
    case LifecycleState::unconfigured:
      return "unconfigured";
    case LifecycleState::configured:
      return "configured";
    case LifecycleState::armed:
      return "armed";
    case LifecycleState::fault:
      return "fault";
    case LifecycleState::shut_down:
      return "shut_down";
  }
  return "unknown";
}

std::string_view to_string(TransitionReason reason) noexcept {
  switch (reason) {
    case TransitionReason::configuration_loaded:
      return "configuration_loaded";
    case TransitionReason::operator_arm:
      return "operator_arm";
    case TransitionReason::operator_disarm:
      return "operator_disarm";
    case TransitionReason::operator_clear_fault:
      return "operator_clear_fault";
    case TransitionReason::operator_shutdown:
      return "operator_shutdown";
    case TransitionReason::user_stop:
      return "user_stop";
    case TransitionReason::actuator_not_answering:
      return "actuator_not_answering";
    case TransitionReason::actuator_bus_fault:
      return "actuator_bus_fault";
    case TransitionReason::overrun_budget_exceeded:
      return "overrun_budget_exceeded";
    case TransitionReason::rt_setup_failed:
      return "rt_setup_failed";
  }
  return "unknown";
}

bool Lifecycle::transition(hal::TimeNs now_ns, LifecycleState from, LifecycleState to,
                           TransitionReason reason) noexcept {
  LifecycleState expected = from;
  if (state_.compare_exchange_strong(expected, to, std::memory_order_acq_rel)) {
    log_.push(now_ns, LogEvent::lifecycle_transition, static_cast<double>(from),
              static_cast<double>(to), static_cast<double>(reason));
    return true;
  }
  log_.push(now_ns, LogEvent::lifecycle_refused, static_cast<double>(expected),
            static_cast<double>(to), static_cast<double>(reason));
  return false;
}

bool Lifecycle::configure(hal::TimeNs now_ns) noexcept {
  return transition(now_ns, LifecycleState::unconfigured, LifecycleState::configured,
                    TransitionReason::configuration_loaded);
}

bool Lifecycle::arm(hal::TimeNs now_ns) noexcept {
  return transition(now_ns, LifecycleState::configured, LifecycleState::armed,
                    TransitionReason::operator_arm);
}

bool Lifecycle::disarm(hal::TimeNs now_ns) noexcept {
  return transition(now_ns, LifecycleState::armed, LifecycleState::configured,
                    TransitionReason::operator_disarm);
}

bool Lifecycle::raise_fault(hal::TimeNs now_ns, TransitionReason reason) noexcept {
  for (const LifecycleState from : {LifecycleState::armed, LifecycleState::configured}) {
    LifecycleState expected = from;
    if (state_.compare_exchange_strong(expected, LifecycleState::fault,
                                       std::memory_order_acq_rel)) {
      fault_reason_.store(reason, std::memory_order_release);
      log_.push(now_ns, LogEvent::lifecycle_transition, static_cast<double>(from),
                static_cast<double>(LifecycleState::fault), static_cast<double>(reason));
      return true;
    }
  }
  log_.push(now_ns, LogEvent::lifecycle_refused, static_cast<double>(state()),
            static_cast<double>(LifecycleState::fault), static_cast<double>(reason));
  return false;
}

bool Lifecycle::clear_fault(hal::TimeNs now_ns) noexcept {
  return transition(now_ns, LifecycleState::fault, LifecycleState::configured,
                    TransitionReason::operator_clear_fault);
}

bool Lifecycle::shut_down(hal::TimeNs now_ns) noexcept {
  LifecycleState current = state();
  while (current != LifecycleState::shut_down) {
    if (state_.compare_exchange_weak(current, LifecycleState::shut_down,
                                     std::memory_order_acq_rel)) {
      log_.push(now_ns, LogEvent::lifecycle_transition, static_cast<double>(current),
                static_cast<double>(LifecycleState::shut_down),
                static_cast<double>(TransitionReason::operator_shutdown));
      return true;
    }
  }
  return false;
}

}  // namespace firmware
