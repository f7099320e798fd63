// Planner threads + RT loop, armed and stopped in a safe order.
#include "firmware/controller_session.hpp"

namespace firmware {

ControllerSession::ControllerSession(const ControllerConfig& config,
                                     const ControllerDevices& devices, PlannerService& planner,
                                     hal::Clock& clock, Lifecycle& lifecycle, LogRing& log,
                                     const CycleMeasurement& measurement)
    : config_(config),
      planner_(planner),
      clock_(clock),
      lifecycle_(lifecycle),
      telemetry_box_(std::make_unique<TelemetryBox>()),
      observed_snapshots_(std::make_unique<SnapshotBox>()) {
  loop_ = std::make_unique<ControlLoop>(
      config,
      ControlLoopPorts{devices.actuator, devices.tracker, devices.commands, planner.hand_box(),
                       planner.snapshot_box(), *telemetry_box_, lifecycle, log,
                       observed_snapshots_.get(), devices.posture_channel},
      planner.eigengrasp_basis());
  driver_ = std::make_unique<PeriodicDriver>(clock, *loop_, lifecycle, log, config.rate_hz,
                                             config.watchdogs.max_overruns_per_s, measurement);
  lifecycle_.configure(clock_.now_ns());
}

ControllerSession::~ControllerSession() {
  stop();
}

bool ControllerSession::arm(bool best_effort, RtSetupReport& report) {
  executor_ = std::make_unique<ThreadTableExecutor>(config_.threads, best_effort, report);
  // The planner first: the loop then finds its boxes already served, and a
  // planner that cannot start leaves no RT thread to unwind.
  if (!planner_.start(*executor_)) {
    report.failures.push_back("the planner threads could not start");
    lifecycle_.raise_fault(clock_.now_ns(), TransitionReason::rt_setup_failed);
    return false;
  }
  lifecycle_.arm(clock_.now_ns());
  stop_rt_.store(false);
  if (!rt_thread_.start(
          thread_spec(config_.threads, ThreadRole::rt_loop), best_effort,
          [this] { driver_->run(stop_rt_); }, report)) {
    lifecycle_.raise_fault(clock_.now_ns(), TransitionReason::rt_setup_failed);
    planner_.stop();
    return false;
  }
  return true;
}

void ControllerSession::stop() noexcept {
  stop_rt_.store(true);
  rt_thread_.join();
  planner_.stop();
}

}  // namespace firmware
