// The RT loop's cycle. Everything here runs on the RT thread after arming:
// no allocation, no locks, no blocking calls, no exceptions.
#include "firmware/control_loop.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>

#include "hal/time_units.hpp"
#include "planner/core/pose.hpp"

namespace firmware {

namespace {

// Bounds the work of one cycle even if a device floods us with input.
constexpr int kMaxCommandEventsPerCycle = 16;

using hal::ns_to_seconds;
using hal::seconds_to_ns;

TransitionReason fault_reason_of(ActuatorHealth health) noexcept {
  return health == ActuatorHealth::bus_fault ? TransitionReason::actuator_bus_fault
                                             : TransitionReason::actuator_not_answering;
}

// The grasp's wrist pose and postures, after its solution_selected record:
// a rotation vector (3 numbers) keeps the pose within two records.
void log_selected_grasp(LogRing& log, hal::TimeNs now_ns,
                        const planner::online::GraspSolution& grasp) noexcept {
  const planner::Pose X_ObjectHand = planner::from_row_major(grasp.X_ObjectHand);
  const Eigen::AngleAxisd rotation(X_ObjectHand.linear());
  const planner::Vector3 rotation_vector = rotation.angle() * rotation.axis();
  const planner::Vector3& position = X_ObjectHand.translation();
  log.push(now_ns, LogEvent::selected_grasp_position, position.x(), position.y(), position.z());
  log.push(now_ns, LogEvent::selected_grasp_rotation, rotation_vector.x(), rotation_vector.y(),
           rotation_vector.z());
  for (std::uint32_t dof = 0; dof < grasp.dof_count; ++dof) {
    log.push(now_ns, LogEvent::selected_grasp_dof, static_cast<double>(dof),
             grasp.pregrasp_dofs_rad[dof], grasp.closed_dofs_rad[dof]);
  }
}

}  // namespace

namespace {

InteractionParams with_eigengrasps(InteractionParams params,
                                   const planner::online::EigengraspBasis& eigengrasps) noexcept {
  params.eigengrasps = eigengrasps;
  return params;
}

}  // namespace

ControlLoop::ControlLoop(const ControllerConfig& config, const ControlLoopPorts& ports,
                         const planner::online::EigengraspBasis& eigengrasps) noexcept
    : ports_(ports),
      wrist_frame_(config.mounting),
      wrist_filter_(config.tracker.filter),
      posture_enabled_(config.posture_channel.enabled),
      posture_(config.posture_channel, eigengrasps),
      envelope_(config.envelope_limits(), config.period_s()),
      interaction_(with_eigengrasps(config.interaction_params(), eigengrasps)),
      tracker_silent_ns_(seconds_to_ns(config.watchdogs.tracker_silent_s)),
      planner_stall_ns_(seconds_to_ns(config.watchdogs.planner_stall_s)),
      recovery_(config.recovery),
      recovery_window_ns_(seconds_to_ns(config.recovery.within_s)) {
  recovery_.open_presses =
      std::clamp<std::uint32_t>(recovery_.open_presses, 1, RecoveryConfig::kMaxOpenPresses);
}

void ControlLoop::set_cycle_measurements(std::uint64_t overruns, std::int64_t last_compute_ns,
                                         std::int64_t max_compute_ns) noexcept {
  telemetry_.overruns = overruns;
  telemetry_.last_compute_ns = last_compute_ns;
  telemetry_.max_compute_ns = max_compute_ns;
}

void ControlLoop::run_cycle(hal::TimeNs now_ns) noexcept {
  ++telemetry_.cycle;
  telemetry_.time_ns = now_ns;
  telemetry_.setpoint_rad.fill(std::numeric_limits<double>::quiet_NaN());
  const LifecycleState at_start = ports_.lifecycle.state();
  if (at_start != LifecycleState::unconfigured && at_start != LifecycleState::shut_down) {
    poll_posture_channel(now_ns);
    poll_tracker(now_ns);
    poll_commands(now_ns);
    if (recovery_requested_) {
      recovery_requested_ = false;
      try_recover(now_ns);
    }
    read_snapshot(now_ns);
    // A command read above may have changed the state.
    const LifecycleState state = ports_.lifecycle.state();
    if (state == LifecycleState::armed) {
      safe_state_entered_ = false;
      // A motor known to be lost gets no motion command, not even this cycle.
      if (watch_actuator_health(now_ns)) {
        command_hand(now_ns);
      }
    } else {
      envelope_synced_ = false;
      if (state == LifecycleState::fault) {
        enter_safe_state_once();
      }
    }
    read_feedback_and_watch(now_ns);
  }
  close_requested_ = false;
  open_requested_ = false;

  telemetry_.lifecycle = ports_.lifecycle.state();
  telemetry_.interaction = interaction_.state();
  telemetry_.tracker_ok = tracker_ok_;
  telemetry_.tracker = ports_.tracker.counters();
  telemetry_.rejected_targets = envelope_.rejected_targets();
  telemetry_.rejected_solutions = interaction_.rejected_solutions();
  ports_.telemetry.write(telemetry_);
}

void ControlLoop::poll_posture_channel(hal::TimeNs now_ns) noexcept {
  if (!posture_enabled_) {
    return;
  }
  hal::PostureChannelReading reading;
  hal::Status status = hal::Status::would_block;
  if (ports_.posture_channel != nullptr) {
    status = ports_.posture_channel->poll(reading);
  }
  const bool failed = status != hal::Status::ok && status != hal::Status::would_block;
  posture_.update(status == hal::Status::ok ? &reading : nullptr, failed, now_ns);
  telemetry_.posture_wish = posture_.wish();
  telemetry_.posture_channel = posture_.counters();
}

void ControlLoop::poll_tracker(hal::TimeNs now_ns) noexcept {
  if (ports_.tracker.poll(sample_) == hal::Status::ok &&
      sample_.status == hal::WristSampleStatus::valid) {
    last_sample_ns_ = now_ns;
    have_sample_ = true;
    const hal::TimeNs sample_time_ns = sample_.time_ns != 0 ? sample_.time_ns : now_ns;
    const WristEstimate estimate =
        wrist_filter_.update(wrist_frame_.object_hand(sample_), sample_time_ns);
    X_ObjectHand_ = estimate.X_ObjectHand;
    wrist_sigma_m_ = estimate.position_sigma_m;
    wrist_sigma_rad_ = estimate.angle_sigma_rad;
    planner::online::HandPoseInput& out = ports_.hand_to_planner.writer_slot();
    out.X_ObjectHand = planner::to_row_major(*X_ObjectHand_);
    out.position_sigma_m = estimate.position_sigma_m;
    out.angle_sigma_rad = estimate.angle_sigma_rad;
    out.posture_wish = posture_.wish();
    telemetry_.has_hand_pose = true;
    telemetry_.X_ObjectHand = out.X_ObjectHand;
    telemetry_.wrist_noise_m = estimate.input_position_noise_m;
    telemetry_.wrist_noise_rad = estimate.input_angle_noise_rad;
    out.time_ns = sample_time_ns;
    ports_.hand_to_planner.publish();
  }
  const bool ok = have_sample_ && now_ns - last_sample_ns_ <= tracker_silent_ns_;
  if (ok != tracker_ok_ && have_sample_) {
    ports_.log.push(now_ns, ok ? LogEvent::tracker_recovered : LogEvent::tracker_lost,
                    ns_to_seconds(now_ns - last_sample_ns_));
  }
  tracker_ok_ = ok;
}

void ControlLoop::poll_commands(hal::TimeNs now_ns) noexcept {
  hal::CommandEvent event;
  for (int polled = 0; polled < kMaxCommandEventsPerCycle; ++polled) {
    if (ports_.commands.poll(event) != hal::Status::ok) {
      break;
    }
    ports_.log.push(now_ns, LogEvent::command_received, static_cast<double>(event.command),
                    ns_to_seconds(now_ns - event.time_ns));
    switch (event.command) {
      case hal::UserCommand::close:
        close_requested_ = true;
        open_requested_ = false;
        close_event_ns_ = event.time_ns;
        break;
      case hal::UserCommand::open:
        open_requested_ = true;
        close_requested_ = false;
        if (ports_.lifecycle.state() == LifecycleState::fault) {
          note_open_press_in_fault(now_ns);
        }
        break;
      case hal::UserCommand::stop:
        ports_.lifecycle.raise_fault(now_ns, TransitionReason::user_stop);
        break;
      case hal::UserCommand::clear_fault:
        ports_.lifecycle.clear_fault(now_ns);
        break;
      case hal::UserCommand::shutdown:
        shutdown_requested_.store(true, std::memory_order_release);
        break;
    }
  }
}

void ControlLoop::read_snapshot(hal::TimeNs now_ns) noexcept {
  // A stalled planner leaves its last snapshot in the box: we keep using it.
  snapshot_ = ports_.snapshots_from_planner.read();
  telemetry_.planner_seen = snapshot_ != nullptr;
  if (snapshot_ == nullptr) {
    telemetry_.solution_count = 0;
    return;
  }
  telemetry_.solution_count = std::min<std::uint32_t>(
      snapshot_->solution_count, static_cast<std::uint32_t>(planner::online::kMaxSolutions));
  if (ports_.snapshots_to_observer != nullptr && snapshot_->sequence != observed_sequence_) {
    observed_sequence_ = snapshot_->sequence;
    ports_.snapshots_to_observer->write(*snapshot_);
  }
  const hal::TimeNs heartbeat_age_ns = now_ns - snapshot_->planner_heartbeat_ns;
  const bool stalled = heartbeat_age_ns > planner_stall_ns_;
  if (stalled != telemetry_.planner_stalled) {
    ports_.log.push(now_ns, stalled ? LogEvent::planner_stalled : LogEvent::planner_recovered,
                    ns_to_seconds(heartbeat_age_ns));
  }
  telemetry_.planner_stalled = stalled;
}

void ControlLoop::command_hand(hal::TimeNs now_ns) noexcept {
  if (!have_feedback_) {
    return;  // never command a posture without knowing where the hand is
  }
  const InteractionState before = interaction_.state();
  // While the hand closes or holds by itself, the setpoint follows its real
  // posture, so a later "open" starts from where the fingers are.
  if (!envelope_synced_ || before == InteractionState::closing ||
      before == InteractionState::holding) {
    envelope_.reset({feedback_.position_rad.data(), feedback_.dof_count});
    envelope_synced_ = true;
  }

  InteractionInputs inputs;
  inputs.now_ns = now_ns;
  inputs.X_ObjectHand = X_ObjectHand_;
  inputs.position_sigma_m = wrist_sigma_m_;
  inputs.angle_sigma_rad = wrist_sigma_rad_;
  inputs.tracker_ok = tracker_ok_;
  inputs.snapshot = snapshot_;
  inputs.close_requested = close_requested_;
  inputs.open_requested = open_requested_;
  inputs.hand_moving = feedback_.moving;
  inputs.setpoint_rad = envelope_.setpoint();
  inputs.posture_wish = posture_enabled_ ? &posture_.wish() : nullptr;
  const InteractionOutputs outputs = interaction_.step(inputs);

  if (interaction_.state() != before) {
    ports_.log.push(now_ns, LogEvent::interaction_transition, static_cast<double>(before),
                    static_cast<double>(interaction_.state()),
                    outputs.selection ? static_cast<double>(outputs.selection->solution_id) : -1.0);
  }
  if (outputs.close_refused) {
    ++telemetry_.close_refused;
    ports_.log.push(now_ns, LogEvent::close_refused_no_tracker);
  }
  if (outputs.selection) {
    if (!telemetry_.has_selection ||
        telemetry_.selected_solution_id != outputs.selection->solution_id) {
      const planner::online::GraspSolution& selected =
          snapshot_->solutions[outputs.selection->index];
      ports_.log.push(now_ns, LogEvent::solution_selected,
                      static_cast<double>(outputs.selection->solution_id),
                      outputs.selection->distance.value, selected.epsilon);
      log_selected_grasp(ports_.log, now_ns, selected);
    }
    telemetry_.selected_solution_id = outputs.selection->solution_id;
    telemetry_.selected_distance = outputs.selection->distance.value;
    telemetry_.selected_translation_m = outputs.selection->distance.translation_m;
  }
  telemetry_.has_selection = outputs.selection.has_value();

  hal::Status status = hal::Status::ok;
  const HandCommand& command = outputs.command;
  switch (command.kind) {
    case HandCommandKind::position: {
      const std::span<const double> setpoint =
          envelope_.apply({command.targets_rad.data(), envelope_.dof_count()});
      status = ports_.actuator.set_position_targets(setpoint);
      if (status == hal::Status::ok || status == hal::Status::would_block) {
        std::copy(setpoint.begin(), setpoint.end(), telemetry_.setpoint_rad.begin());
      }
      break;
    }
    case HandCommandKind::close:
      status =
          ports_.actuator.close_with_torque_stop(envelope_.limit_close_torque(command.torque_nm));
      ++telemetry_.close_commands;
      telemetry_.last_close_latency_ns = now_ns - close_event_ns_;
      break;
    case HandCommandKind::hold:
      status = ports_.actuator.hold();
      break;
    case HandCommandKind::none:
      break;
  }
  if (status != hal::Status::ok && status != hal::Status::would_block) {
    count_failure(now_ns, status);
  }
}

void ControlLoop::read_feedback_and_watch(hal::TimeNs now_ns) noexcept {
  HandFeedback feedback;
  if (ports_.actuator.read_feedback(feedback) == hal::Status::ok) {
    feedback_ = feedback;
    have_feedback_ = true;
    telemetry_.dof_count = std::min<std::uint32_t>(feedback.dof_count, kMaxHandDofs);
    telemetry_.measured_rad = feedback.position_rad;
  }
  watch_actuator_health(now_ns);
}

bool ControlLoop::watch_actuator_health(hal::TimeNs now_ns) noexcept {
  const ActuatorHealth health = ports_.actuator.health();
  if (health != ActuatorHealth::ok && health != telemetry_.actuator_health) {
    ports_.log.push(now_ns, LogEvent::actuator_fault, static_cast<double>(health));
  }
  telemetry_.actuator_health = health;
  if (health == ActuatorHealth::ok) {
    return true;
  }
  const LifecycleState state = ports_.lifecycle.state();
  if (state == LifecycleState::armed || state == LifecycleState::configured) {
    ports_.lifecycle.raise_fault(now_ns, fault_reason_of(health));
  }
  if (ports_.lifecycle.state() == LifecycleState::fault) {
    enter_safe_state_once();  // in this very cycle, not the next
  }
  return false;
}

void ControlLoop::enter_safe_state_once() noexcept {
  if (!safe_state_entered_) {
    ports_.actuator.stop();
    safe_state_entered_ = true;
    envelope_synced_ = false;
  }
}

void ControlLoop::note_open_press_in_fault(hal::TimeNs now_ns) noexcept {
  if (open_presses_ == recovery_.open_presses) {  // full: drop the oldest
    std::copy(open_presses_ns_.begin() + 1, open_presses_ns_.begin() + open_presses_,
              open_presses_ns_.begin());
    --open_presses_;
  }
  open_presses_ns_[open_presses_++] = now_ns;
  if (open_presses_ == recovery_.open_presses &&
      now_ns - open_presses_ns_[0] <= recovery_window_ns_) {
    recovery_requested_ = true;
    open_presses_ = 0;
  }
}

// Clears the latched fault and re-arms only when what failed answers again:
// the actuator healthy (its replies arrive, the bus is active) and the
// tracker streaming. The first armed cycle then runs the "open" of the
// gesture from the posture the hand is in (the envelope restarts from the
// feedback), so the fingers open at the envelope's rates: no jump.
void ControlLoop::try_recover(hal::TimeNs now_ns) noexcept {
  if (ports_.lifecycle.state() != LifecycleState::fault) {
    return;
  }
  std::optional<RecoveryRefusal> refused;
  const ActuatorHealth health = ports_.actuator.health();
  if (!recovery_.enabled) {
    refused = RecoveryRefusal::disabled;
  } else if (ports_.lifecycle.fault_reason() == TransitionReason::rt_setup_failed) {
    refused = RecoveryRefusal::not_recoverable;
  } else if (health == ActuatorHealth::bus_fault) {
    refused = RecoveryRefusal::actuator_bus_fault;
  } else if (health != ActuatorHealth::ok || !have_feedback_) {
    refused = RecoveryRefusal::actuator_not_answering;
  } else if (!tracker_ok_) {
    refused = RecoveryRefusal::tracker_silent;
  }
  if (refused) {
    ++telemetry_.recoveries_refused;
    ports_.log.push(now_ns, LogEvent::recovery_refused, static_cast<double>(*refused));
    return;
  }
  const TransitionReason reason = ports_.lifecycle.fault_reason();
  if (ports_.lifecycle.clear_fault(now_ns) && ports_.lifecycle.arm(now_ns)) {
    ++telemetry_.recoveries;
    ports_.log.push(now_ns, LogEvent::fault_recovered, static_cast<double>(reason));
    envelope_synced_ = false;
    open_requested_ = true;
    close_requested_ = false;
  }
}

void ControlLoop::count_failure(hal::TimeNs now_ns, hal::Status status) noexcept {
  ++telemetry_.actuator_command_failures;
  ports_.log.push(now_ns, LogEvent::actuator_command_failed, static_cast<double>(status));
}

}  // namespace firmware
