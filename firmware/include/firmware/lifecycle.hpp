// The controller's lifecycle (issue 8): unconfigured -> configured -> armed,
// a latched fault state left only by an explicit clear, and shut down.
// Every transition, and every refused one, is logged with its reason.
#pragma once

#include <atomic>
#include <cstdint>
#include <string_view>

#include "firmware/log_ring.hpp"

namespace firmware {

enum class LifecycleState : std::uint8_t { unconfigured, configured, armed, fault, shut_down };

enum class TransitionReason : std::uint8_t {
  configuration_loaded,
  operator_arm,
  operator_disarm,
  operator_clear_fault,
  operator_shutdown,
  user_stop,
  actuator_not_answering,
  actuator_bus_fault,
  overrun_budget_exceeded,
  rt_setup_failed,
};

std::string_view to_string(LifecycleState state) noexcept;
std::string_view to_string(TransitionReason reason) noexcept;

class Lifecycle {
 public:
  explicit Lifecycle(LogRing& log) noexcept : log_(log) {}

  // Any thread.
  // \note real-time safe
  LifecycleState state() const noexcept { return state_.load(std::memory_order_acquire); }

  // Control thread: unconfigured -> configured.
  bool configure(hal::TimeNs now_ns) noexcept;
  // Control thread, or the RT loop re-arming after a recovery: configured -> armed.
  // \note real-time safe
  bool arm(hal::TimeNs now_ns) noexcept;
  // Control thread: armed -> configured.
  bool disarm(hal::TimeNs now_ns) noexcept;
  // Any thread (the RT loop on a fault it detects): armed or configured ->
  // fault. Latched: only clear_fault() leaves it. False if already faulted or
  // shut down (the first reason is kept).
  // \note real-time safe
  bool raise_fault(hal::TimeNs now_ns, TransitionReason reason) noexcept;
  // Any thread, on an explicit command only (the clear_fault command, the RT
  // loop's recovery gesture): fault -> configured (re-arming is a separate,
  // deliberate step).
  // \note real-time safe
  bool clear_fault(hal::TimeNs now_ns) noexcept;
  // Control thread: any state -> shut down (final).
  bool shut_down(hal::TimeNs now_ns) noexcept;

  // The reason of the latest fault (meaningful in state fault). Any thread.
  TransitionReason fault_reason() const noexcept {
    return fault_reason_.load(std::memory_order_acquire);
  }

 private:
  bool transition(hal::TimeNs now_ns, LifecycleState from, LifecycleState to,
                  TransitionReason reason) noexcept;

  LogRing& log_;
  std::atomic<LifecycleState> state_{LifecycleState::unconfigured};
  std::atomic<TransitionReason> fault_reason_{TransitionReason::configuration_loaded};
};

}  // namespace firmware
