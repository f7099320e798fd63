// The armed controller, device-independent: the RT loop (ControlLoop driven
// by a PeriodicDriver on the rt_loop thread: SCHED_FIFO, pinned) connected
// through the planner's latest-value boxes to the on-line planner, whose
// threads come from the same thread table. handctl run builds it over the
// Linux drivers; tests build it over doubles. Control thread only.
#pragma once

#include <atomic>
#include <memory>

#include "firmware/control_loop.hpp"
#include "firmware/controller_config.hpp"
#include "firmware/lifecycle.hpp"
#include "firmware/log_ring.hpp"
#include "firmware/periodic_driver.hpp"
#include "firmware/planner_service.hpp"
#include "firmware/realtime_setup.hpp"
#include "firmware/thread_table_executor.hpp"
#include "hal/clock.hpp"
#include "hal/command_input.hpp"
#include "hal/posture_channel.hpp"

namespace firmware {

struct ControllerDevices {
  HandActuator& actuator;
  WristTracker& tracker;
  hal::CommandInput& commands;
  hal::PostureChannelInput* posture_channel = nullptr;  // none: nullptr
};

class ControllerSession {
 public:
  // Configuration time; every reference must outlive the session. Moves the
  // lifecycle to configured.
  ControllerSession(const ControllerConfig& config, const ControllerDevices& devices,
                    PlannerService& planner, hal::Clock& clock, Lifecycle& lifecycle, LogRing& log,
                    const CycleMeasurement& measurement = {});
  ~ControllerSession();
  ControllerSession(const ControllerSession&) = delete;
  ControllerSession& operator=(const ControllerSession&) = delete;

  // Starts the planner threads, arms, starts the RT thread. Without
  // best_effort a refused scheduling attribute stops it (report says which);
  // false: nothing is left running and the lifecycle is in fault.
  bool arm(bool best_effort, RtSetupReport& report);
  // Stops the RT loop first (the caller then leaves the motors idle), then
  // the planner threads. Idempotent.
  void stop() noexcept;

  ControlLoop& loop() noexcept { return *loop_; }
  const CycleStats& cycle_stats() const noexcept { return driver_->stats(); }
  // The RT loop's newest telemetry; read from the control thread only.
  TelemetryBox& telemetry_box() noexcept { return *telemetry_box_; }
  // The planner's snapshots as the RT loop read them (a copy of each new
  // one): the solutions the loop selects from, for the session report; one
  // reader, the control thread.
  SnapshotBox& observed_snapshots() noexcept { return *observed_snapshots_; }

 private:
  const ControllerConfig& config_;
  PlannerService& planner_;
  hal::Clock& clock_;
  Lifecycle& lifecycle_;
  std::unique_ptr<TelemetryBox> telemetry_box_;
  std::unique_ptr<SnapshotBox> observed_snapshots_;
  std::unique_ptr<ControlLoop> loop_;
  std::unique_ptr<PeriodicDriver> driver_;
  std::unique_ptr<ThreadTableExecutor> executor_;
  std::atomic<bool> stop_rt_{false};
  SpecifiedThread rt_thread_;
};

}  // namespace firmware
