// One controller for handctl and handsim; see the header.
#include "firmware/controller_assembly.hpp"

#include <string_view>
#include <vector>

#include "drivers/barrett/hand_setup.hpp"

namespace firmware {

namespace {

drivers::flock::TrackerConfig flock_config_for(const ControllerConfig& config) {
  drivers::flock::TrackerConfig tracker;
  tracker.serial.baud = config.tracker.baud;
  tracker.format = config.tracker.format == "position-matrix"
                       ? drivers::flock::RecordFormat::position_matrix
                       : drivers::flock::RecordFormat::position_angles;
  tracker.conversion.range_in = config.tracker.range_in;
  return tracker;
}

}  // namespace

ControllerAssembly::ControllerAssembly(const ControllerConfig& config, hal::Clock& rt_clock,
                                       const AssemblyOptions& options)
    : config_(config),
      rt_clock_(rt_clock),
      options_(options),
      log_(std::make_unique<LogRing>()),
      lifecycle_(*log_) {}

ControllerAssembly::~ControllerAssembly() {
  stop();
}

std::unique_ptr<ControllerAssembly> ControllerAssembly::create(const ControllerConfig& config,
                                                               hal::Clock& rt_clock,
                                                               const AssemblyOptions& options,
                                                               std::string& error) {
  std::unique_ptr<ControllerAssembly> assembly(new ControllerAssembly(config, rt_clock, options));
  assembly->planner_ = ControllerPlanner::build(config, rt_clock, error, options.routing);
  if (!assembly->planner_) {
    return nullptr;
  }
  return assembly;
}

bool ControllerAssembly::bring_up_barrett(hal::CanBus& can, hal::Clock& bring_up_clock,
                                          std::string& error) {
  drivers::barrett::HandSetup setup(can, bring_up_clock);
  std::vector<drivers::barrett::NodeInfo> found;
  std::string problem;
  if (setup.bring_up(found, problem) != hal::Status::ok) {
    error = "hand on " + config_.can_interface + " did not come up: " + problem;
    return false;
  }
  if (setup.initialise_hand() != hal::Status::ok || setup.configure_hand() != hal::Status::ok) {
    error = "hand initialisation (HI) failed on " + config_.can_interface;
    return false;
  }
  link_ = std::make_unique<drivers::barrett::HandLink>(can, rt_clock_, setup.hand_table(),
                                                       drivers::barrett::HandLinkConfig{});
  barrett_ = std::make_unique<BarrettHandActuator>(*link_, BarrettActuatorConfig{});
  can_ = &can;
  actuator_ = barrett_.get();
  return true;
}

bool ControllerAssembly::bring_up(const AssemblyDevices& devices, hal::Clock& bring_up_clock,
                                  std::string& error) {
  if ((devices.can == nullptr) == (devices.actuator == nullptr)) {
    error = "the device set needs either a CAN bus or an actuator";
    return false;
  }
  if (devices.can != nullptr) {
    if (!bring_up_barrett(*devices.can, bring_up_clock, error)) {
      return false;
    }
  } else {
    actuator_ = devices.actuator;
  }
  std::vector<std::string_view> actuator_dofs;
  for (std::size_t dof = 0; dof < actuator_->dof_count(); ++dof) {
    actuator_dofs.push_back(actuator_->dof_name(dof));
  }
  error = config_.dof_order_error("the hand's actuator", actuator_dofs);
  if (!error.empty()) {
    return false;
  }
  // The driver sleeps only in start(); afterwards the RT thread just reads
  // the time, which is the RT clock's whenever the loop runs.
  flock_ = std::make_unique<drivers::flock::FlockTracker>(devices.tracker_port, bring_up_clock,
                                                          flock_config_for(config_));
  if (flock_->start() != hal::Status::ok) {
    error = "Flock of Birds on '" + config_.tracker.port + "' did not start streaming";
    return false;
  }
  tracker_ = std::make_unique<FlockWristTracker>(*flock_);
  session_ = std::make_unique<ControllerSession>(
      config_, ControllerDevices{*actuator_, *tracker_, devices.commands, devices.posture_channel},
      *planner_, rt_clock_, lifecycle_, *log_, options_.measurement);
  return true;
}

bool ControllerAssembly::arm(bool best_effort, RtSetupReport& report) {
  armed_ = session_->arm(best_effort, report);
  return armed_;
}

void ControllerAssembly::stop() noexcept {
  if (session_) {
    session_->stop();
  } else if (planner_) {
    planner_->stop();
  }
  if (!armed_) {
    return;
  }
  armed_ = false;
  try {
    at_stop_ = live_report();
  } catch (...) {  // out of memory at shut-down: report() then reads the counters anew
  }
  if (link_) {
    (void)link_->send_stop();  // the loop is gone: leave the motors idle
  }
}

ControllerReport ControllerAssembly::report() const {
  return at_stop_ ? *at_stop_ : live_report();
}

ControllerReport ControllerAssembly::live_report() const {
  ControllerReport r;
  r.rate_hz = config_.rate_hz;
  r.hand = config_.hand_model;
  r.object = config_.object_mesh;
  r.tester_threads = planner_->tester_count();
  r.planner_lockstep = planner_->lockstep();
  r.planner = planner_->counters();
  r.lifecycle = std::string(to_string(lifecycle_.state()));
  if (lifecycle_.state() == LifecycleState::fault) {
    r.fault_reason = std::string(to_string(lifecycle_.fault_reason()));
  }
  r.log_records_dropped = log_->dropped();
  if (!session_) {
    return r;
  }
  const CycleStats& stats = session_->cycle_stats();
  r.cycles = stats.cycles;
  r.overruns = stats.overruns;
  r.missed_releases = stats.missed_releases;
  r.compute_over_period = stats.compute_over_period;
  r.wake_latency = stats.wake_latency.summary();
  r.compute = stats.compute.summary();
  r.compute_p999_ns = stats.compute.percentile_ns(0.999);
  r.wake_latency_p99_ns = stats.wake_latency.percentile_ns(0.99);
  if (stats.allocations_counted) {
    r.allocations_after_arm = stats.allocations_after_arm;
  }
  const ControlTelemetry& telemetry = session_->loop().telemetry();
  r.interaction = std::string(to_string(session_->loop().interaction_state()));
  r.close_commands = telemetry.close_commands;
  r.close_refused = telemetry.close_refused;
  r.last_close_latency_ns = telemetry.last_close_latency_ns;
  r.rejected_targets = telemetry.rejected_targets;
  r.rejected_solutions = telemetry.rejected_solutions;
  r.recoveries = telemetry.recoveries;
  r.recoveries_refused = telemetry.recoveries_refused;
  r.solutions_seen_by_loop = telemetry.solution_count;
  r.planner_stalled_at_end = telemetry.planner_stalled;
  if (can_ != nullptr) {
    r.has_can = true;
    r.can = can_->counters();
    r.hand_link = link_->counters();
  }
  const drivers::flock::TrackerCounters tracker = flock_->counters();
  r.tracker_samples = telemetry.tracker.samples;
  r.tracker_resyncs = tracker.parser.resyncs;
  r.tracker_rejected_bytes = tracker.parser.bytes_dropped;
  r.tracker_out_of_range = telemetry.tracker.out_of_range;
  r.posture_channel_enabled = config_.posture_channel.enabled;
  r.posture_channel = telemetry.posture_channel;
  return r;
}

}  // namespace firmware
