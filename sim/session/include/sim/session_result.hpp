// What one handsim session measured: the figures of the report (issue 9's
// JSON keys) plus the details the summary and the expectations need.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "firmware/controller_report.hpp"
#include "sim/barrett_motion_audit.hpp"
#include "sim/session_monitor.hpp"

namespace sim {

struct LiftOutcome {
  bool held = false;
  double max_displacement_m = 0.0;
  double max_rotation_rad = 0.0;
  double initial_penetration_m = 0.0;
  std::array<bool, 6> held_per_direction{};  // gravity along +x, -x, +y, -y, +z, -z
};

// The user's posture wish at the first "close" against the grasp executed
// (eigengrasp amplitudes in the hand's units; NaN where nothing was wished,
// everywhere with the posture channel off).
struct PostureAtClose {
  std::vector<double> wished_amplitudes;
  std::vector<double> grasp_amplitudes;  // the executed grasp's pre-grasp
};

struct SessionResult {
  std::string scenario;
  std::string hand;
  std::string object;
  std::string mode;  // "lockstep" or "realtime"
  std::uint64_t seed = 0;

  bool grasp_held = false;
  std::optional<double> time_to_first_preshape_s;  // from arming
  std::optional<double> time_to_close_s;           // from arming to the "close" press
  // The pre-shape's target: each change of the grasp the hand pre-shapes for
  // (a new selected solution while pre-shaping), and the most of them in any
  // one second of armed time (flicker, as the user sees it).
  std::uint64_t target_changes = 0;
  std::uint32_t max_target_changes_per_s = 0;
  // The wrist filter's on-line estimate of the input's noise, at the end.
  double wrist_noise_estimate_m = 0.0;
  double wrist_noise_estimate_rad = 0.0;
  // The posture channel (posture_channel.enabled): its counters at the end.
  bool posture_channel_enabled = false;
  firmware::PostureChannelCounters posture_channel{};
  std::optional<PostureAtClose> posture_at_close;
  std::optional<double> epsilon;         // planned epsilon of the grasp executed
  std::optional<LiftOutcome> lift_test;  // of the first executed grasp
  // The first executed grasp: what the planner planned and what the hand did.
  std::vector<double> planned_closed_dofs_rad;
  std::vector<double> executed_dofs_rad;
  std::optional<LiftOutcome> planned_lift_test;
  // DOFs the simulated motors stopped on the object at the lift (hands
  // without a CAN model; the Barrett emulator does not report it).
  std::optional<std::uint32_t> dofs_stopped_on_object;  // the same test at the planned grasp
  double grasp_position_error_m = 0.0;                  // true wrist vs planned, at "close"
  std::uint32_t approaches_tried = 0;
  // The minimum_jerk user (issue 16 §3): from the first reach's start to the
  // controller holding the grasp that then passed the lift test (unset: none
  // held); reaches started again, and grasps that slipped in the lift test.
  std::optional<double> time_to_hold_s;
  std::uint32_t retries = 0;
  std::uint32_t slips = 0;
  std::uint32_t grasps_executed = 0;
  std::uint32_t grasps_held = 0;

  // RT loop
  double rate_hz = 0.0;           // configured
  double measured_rate_hz = 0.0;  // cycles per second of the loop's clock while armed
  std::uint64_t cycles = 0;
  std::uint64_t overruns = 0;                 // on the loop's clock
  std::uint64_t missed_releases = 0;          // realtime: release points skipped after overruns
  std::uint64_t wall_cycles_over_period = 0;  // lockstep: wall compute > period (host load)
  double compute_us_p999 = 0.0;               // wall-clock compute time of run_cycle
  double compute_us_max = 0.0;
  double latency_us_p99 = 0.0;  // wake-up latency on the loop's clock
  double latency_us_max = 0.0;
  // Realtime: the thread attributes refused in best-effort mode (SCHED_FIFO
  // without the privilege, ...).
  std::vector<std::string> rt_setup_failures;
  // Realtime: how late the simulated devices stepped after their 1 ms ticks
  // (the world thread's wake-up latency plus the previous tick's work).
  double device_step_late_us_p99 = 0.0;
  double device_step_late_us_max = 0.0;
  // Realtime: how long stepping the devices (with their ODE contact queries) took.
  double device_step_us_p99 = 0.0;
  double device_step_us_max = 0.0;
  std::optional<std::uint64_t> allocations_after_arm;  // nullopt: not measured

  // CAN (host side); absent for hands without a CAN model.
  bool has_can = false;
  std::uint64_t can_frames_tx = 0;
  std::uint64_t can_frames_rx = 0;
  double can_bus_load = 0.0;  // fraction of 1 Mbit/s, nominal bits

  std::uint64_t tracker_records = 0;
  std::uint64_t tracker_resyncs = 0;
  std::uint64_t tracker_rejected_bytes = 0;

  // Controller state at the end.
  std::string lifecycle;
  std::string fault_reason;  // empty unless lifecycle is fault
  std::string interaction;
  std::uint64_t close_refused = 0;
  // Every puck still answering is idle (motors stopped) at the end.
  bool motors_stopped = false;
  std::uint64_t close_commands = 0;

  // Planner
  std::uint64_t planner_slices = 0;
  std::uint64_t stage1_steps = 0;
  std::uint64_t stage2_closings = 0;
  std::uint64_t stage2_accepted = 0;
  std::uint64_t stage2_hold_checks = 0;  // lift tests before showing (planner.hold_check)
  std::uint64_t stage2_not_held = 0;     // of which dropped

  double simulated_s = 0.0;
  double wall_s = 0.0;
  bool user_gave_up = false;

  // Faults: when the first was injected (from arming); the bus analyser's
  // figures (CAN hands); from the injection to the last motion command on
  // the bus (0: none after it).
  std::optional<double> fault_injected_at_s;
  std::optional<MotionAuditFigures> bus_audit;
  std::optional<double> reaction_s;
  // Bus-analyser times from arming.
  std::optional<double> last_motion_before_fault_s;
  std::optional<double> first_stop_after_fault_s;

  // Resident memory each second and the planner's closings each minute.
  SessionMonitorFigures monitor;

  // After the first recovery: the largest change of any simulated DOF from
  // one RT cycle to the next (the fingers must not jump).
  std::optional<double> max_dof_step_after_recovery_rad;

  // The controller's own report (the schema handctl run writes too).
  firmware::ControllerReport controller;

  // Expectations of the scenario that failed, one line each; empty: all held.
  std::vector<std::string> failed_expectations;
};

}  // namespace sim
