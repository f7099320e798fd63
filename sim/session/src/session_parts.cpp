// Pieces both session runners use; see the header.
#include "session_parts.hpp"

#include <algorithm>
#include <limits>
#include <stdexcept>

namespace sim::detail {

namespace {

// The transmitter stands this far from the object along world -x, so every
// wrist position of a scenario stays inside the 36-inch range in the
// forward hemisphere.
constexpr double kTrackerOffset_m = 0.45;

}  // namespace

SessionResult start_result(const Scenario& scenario, const firmware::ControllerConfig& config,
                           const char* mode) {
  SessionResult result;
  result.scenario = scenario.name;
  result.hand = config.hand_model;
  result.object = config.object_mesh;
  result.mode = mode;
  result.rate_hz = config.rate_hz;
  result.seed = scenario.seed;
  result.posture_channel_enabled = config.posture_channel.enabled;
  return result;
}

void record_controller(SessionResult& result, const firmware::ControllerReport& report) {
  result.controller = report;
  result.cycles = report.cycles;
  result.overruns = report.overruns;
  result.missed_releases = report.missed_releases;
  result.wall_cycles_over_period = report.compute_over_period;
  result.compute_us_p999 = static_cast<double>(report.compute_p999_ns) * 1e-3;
  result.compute_us_max = static_cast<double>(report.compute.max_ns) * 1e-3;
  result.latency_us_p99 = static_cast<double>(report.wake_latency_p99_ns) * 1e-3;
  result.latency_us_max = static_cast<double>(report.wake_latency.max_ns) * 1e-3;
  result.allocations_after_arm = report.allocations_after_arm;
  result.lifecycle = report.lifecycle;
  result.fault_reason = report.fault_reason;
  result.interaction = report.interaction;
  result.close_refused = report.close_refused;
  result.close_commands = report.close_commands;
  result.planner_slices = report.planner.pipeline.slices;
  result.stage1_steps = report.planner.pipeline.stage1_steps;
  result.stage2_closings = report.planner.pipeline.stage2_closings;
  result.stage2_accepted = report.planner.pipeline.stage2_accepted;
  result.stage2_hold_checks = report.planner.pipeline.stage2_hold_checks;
  result.stage2_not_held = report.planner.pipeline.stage2_not_held;
  result.tracker_records = report.tracker_samples;
  result.posture_channel = report.posture_channel;
  result.tracker_resyncs = report.tracker_resyncs;
  result.tracker_rejected_bytes = report.tracker_rejected_bytes;
  if (report.has_can) {
    result.can_frames_tx = report.can.frames_tx;
    result.can_frames_rx = report.can.frames_rx;
  }
}

UserWorld make_world(const planner::models::HandModel& hand,
                     const planner::models::ObjectModel& object,
                     const firmware::ControllerConfig& config) {
  UserWorld world;
  world.X_WorldObject = object.X_WorldObject;
  world.center_Object = object.mass.center_of_mass_m;
  world.R_HandApproach = hand.X_HandApproach().linear();
  world.X_WorldTracker = planner::Pose::Identity();
  world.X_WorldTracker.translation() =
      object.X_WorldObject * world.center_Object - planner::Vector3(kTrackerOffset_m, 0.0, 0.0);
  world.X_SensorWrist = config.mounting.X_SensorWrist;
  world.X_WristHand = config.mounting.X_WristHand;
  return world;
}

FlockTrackerConfig tracker_config_for(const Scenario& scenario) {
  FlockTrackerConfig config;
  config.seed = scenario.seed;
  config.position_noise_m = scenario.tracker.position_noise_m;
  config.angle_noise_rad = scenario.tracker.angle_noise_rad;
  config.byte_drop_probability = scenario.tracker.byte_drop_probability;
  config.drift_m_per_s = scenario.tracker.drift_m_per_s;
  config.dropout_rate_hz = scenario.tracker.dropout_rate_hz;
  config.max_dropout_s = scenario.tracker.max_dropout_s;
  auto windows = [](const std::vector<std::array<double, 2>>& from, auto& to) {
    for (const auto& window : from) {
      to.push_back({kArmTimeNs + to_ns(window[0]), kArmTimeNs + to_ns(window[1])});
    }
  };
  windows(scenario.tracker.silences_s, config.silences);
  windows(scenario.tracker.garbage_s, config.garbage);
  windows(scenario.tracker.wrong_baud_s, config.wrong_baud);
  config.wrong_baud_ratio = scenario.tracker.wrong_baud_ratio;
  return config;
}

std::vector<planner::Vector3> approach_directions(const Scenario& scenario) {
  std::vector<planner::Vector3> approaches;
  for (const auto& from : scenario.approaches_from) {
    approaches.emplace_back(from[0], from[1], from[2]);
  }
  return approaches;
}

void check_faults_fit(const Scenario& scenario, const SimulatedHandRig& rig) {
  const CanFaults& can = scenario.can;
  if (!rig.has_can() &&
      (can.puck_silent_at_s || can.bus_off_at_s || can.puck_late_at_s || can.error_passive_at_s ||
       can.error_burst_at_s || can.foreign_frames_at_s || can.send_stall_at_s)) {
    throw std::runtime_error("scenario '" + scenario.name + "' (" + scenario.source +
                             "): can faults need a CAN hand; '" + scenario.hand +
                             "' runs on simulated motors");
  }
}

const planner::online::GraspSolution* find_solution(
    const planner::online::SolutionSnapshot& snapshot, std::uint64_t id) {
  for (std::uint32_t i = 0; i < snapshot.solution_count; ++i) {
    if (snapshot.solutions[i].solution_id == id) {
      return &snapshot.solutions[i];
    }
  }
  return nullptr;
}

LiftOutcome lift_outcome(const planner::closing::LiftTestResult& result) {
  LiftOutcome outcome;
  outcome.held = result.held;
  outcome.max_displacement_m = result.max_displacement_m;
  outcome.max_rotation_rad = result.max_rotation_rad;
  outcome.initial_penetration_m = result.initial_penetration_m;
  outcome.held_per_direction = result.held_per_direction;
  return outcome;
}

void record_close(SessionResult& result, hal::TimeNs now_ns, const ScriptedUser& user,
                  planner::online::GraspSolution& executed) {
  ++result.grasps_executed;
  if (result.time_to_close_s) {
    return;
  }
  result.time_to_close_s = to_s(now_ns - kArmTimeNs);
  if (const planner::online::GraspSolution* shown = user.shown_grasp()) {
    executed = *shown;
    result.epsilon = executed.epsilon;
    result.planned_closed_dofs_rad.assign(executed.closed_dofs_rad.begin(),
                                          executed.closed_dofs_rad.begin() + executed.dof_count);
    result.grasp_position_error_m = (planner::from_row_major(executed.X_ObjectHand).translation() -
                                     user.X_ObjectHand().translation())
                                        .norm();
  }
}

void record_posture_at_close(SessionResult& result, const firmware::ControlTelemetry& telemetry,
                             const planner::online::GraspSolution& executed) {
  if (result.posture_at_close) {
    return;
  }
  PostureAtClose& at_close = result.posture_at_close.emplace();
  const planner::online::PostureWish& wish = telemetry.posture_wish;
  const std::size_t count =
      std::min<std::size_t>(executed.amplitude_count, planner::online::kMaxSolutionAmplitudes);
  for (std::size_t k = 0; k < count; ++k) {
    at_close.wished_amplitudes.push_back(wish.wishes(k) ? wish.amplitudes[k]
                                                        : std::numeric_limits<double>::quiet_NaN());
    at_close.grasp_amplitudes.push_back(executed.pregrasp_amplitudes[k]);
  }
}

void record_lift(SessionResult& result, planner::closing::LiftTest& lift_test,
                 const planner::models::HandModel& hand, const planner::Pose& grasp_X_ObjectHand,
                 const HandPosture& posture, bool controller_holding,
                 const planner::online::GraspSolution& executed,
                 std::optional<std::uint32_t> dofs_stopped_on_object) {
  const planner::closing::LiftTestResult lift =
      lift_test.run(grasp_X_ObjectHand, posture.dofs(), posture.breakaway());
  const bool held = controller_holding && lift.held;
  result.grasps_held += held ? 1U : 0U;
  if (result.lift_test) {
    return;
  }
  result.lift_test = lift_outcome(lift);
  result.grasp_held = held;
  result.executed_dofs_rad.assign(posture.dofs().begin(), posture.dofs().end());
  result.dofs_stopped_on_object = dofs_stopped_on_object;
  if (executed.dof_count == hand.dof_count()) {
    // The planner's closed posture has no breakaway record here; the
    // comparison is indicative.
    const std::vector<double> no_breakaway(hand.dof_count(), std::nan(""));
    result.planned_lift_test = lift_outcome(
        lift_test.run(planner::from_row_major(executed.X_ObjectHand),
                      std::span<const double>(executed.closed_dofs_rad.data(), executed.dof_count),
                      no_breakaway));
  }
}

void record_reaction(SessionResult& result) {
  if (!result.bus_audit || !result.bus_audit->mark_ns) {
    return;
  }
  const MotionAuditFigures& audit = *result.bus_audit;
  const hal::TimeNs mark_ns = *audit.mark_ns;
  result.reaction_s =
      audit.last_motion_after_mark_ns ? to_s(*audit.last_motion_after_mark_ns - mark_ns) : 0.0;
  if (audit.last_motion_before_mark_ns) {
    result.last_motion_before_fault_s = to_s(*audit.last_motion_before_mark_ns - kArmTimeNs);
  }
  if (audit.first_stop_after_mark_ns) {
    result.first_stop_after_fault_s = to_s(*audit.first_stop_after_mark_ns - kArmTimeNs);
  }
}

}  // namespace sim::detail
