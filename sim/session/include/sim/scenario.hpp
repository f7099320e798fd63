// A handsim scenario: which hand grasps which object, how the scripted user
// approaches it, what faults are injected, and what the run must achieve.
// Loaded from YAML (scenario_loader.hpp) or built in code (default_scenario).
// Units are SI; directions are in the object frame, pointing from the object
// toward the hand (as grasp-tool's --approach-from).
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "sim/posture_channel_script.hpp"

namespace sim {

// The arm between the user's intent and the wrist: a second-order lag (as an
// arm under indirect neural control: late, and overshooting when the damping
// ratio is below 1). natural_frequency_hz 0: none, the wrist is the intent.
struct ArmLag {
  double natural_frequency_hz = 0.0;
  double damping_ratio = 0.5;
};

// How the user's wrist moves toward the object and toward the grasp shown.
enum class ReachStyle : std::uint8_t {
  // At speed_m_per_s and turn_rad_per_s along the scenario's approaches
  // (the paper's §3 user, steady and exact).
  steady,
  // Human reaches (human_reach.hpp): minimum-jerk sub-movements from a random
  // start, with noise, corrections toward the pre-shape shown, and a new
  // direction when a grasp slips (issue 16 §3).
  minimum_jerk,
};

// The minimum_jerk user. Directions are drawn from the scenario's seed.
struct HumanReachBehaviour {
  // Each attempt starts this far from the object's centre (uniform), from a
  // direction uniform over the sphere's cap at least min_elevation_rad above
  // the table (world horizontal), so no reach comes from under the table.
  double start_distance_min_m = 0.30;
  double start_distance_max_m = 0.50;
  double min_elevation_rad = 0.26;  // 15 deg
  // Fitts' law for a sub-movement's duration: intercept + slope *
  // log2(1 + distance / width), the longer of the position's and the
  // rotation's (a 40 cm reach takes 0.9 s, a 2 cm correction 0.34 s).
  double fitts_intercept_s = 0.10;
  double fitts_slope_s = 0.15;
  double fitts_width_m = 0.01;
  double fitts_width_rad = 0.05;
  // Signal-dependent noise (Harris & Wolpert 1998): a sub-movement's end
  // misses its aim by a normal error whose standard deviation is this
  // fraction of the distance (and the angle) moved, so corrections shrink.
  double endpoint_noise = 0.05;
  // The path's sideways wander: its peak is normal with this fraction of the
  // distance as standard deviation, perpendicular to the move.
  double path_noise = 0.02;
  // From seeing a new pre-shape (or the hand short of it) to the correction.
  double reaction_s = 0.15;
  // The pre-shape's wrist pose this far from where the hand is heading: correct.
  double correction_m = 0.005;
  double correction_rad = 0.05;
  // Before any pre-shape is shown the reach aims at the object, stopping
  // this far from its centre (the wrist frame: a Barrett grasp's wrist is
  // 0.15-0.25 m out; aimed at min_distance_m, the hand at full speed swept
  // its fingers into a mug before the pre-shape shown mid-reach could turn
  // it, and a finger whose inner link hit it broke away for the rest of the
  // session).
  double aim_distance_m = 0.20;
  // The hand goes first to this far back along the grasp's approach axis,
  // then straight in.
  double standoff_m = 0.05;
  // A pre-shape shown this long without the tolerances met: close anyway.
  double close_timeout_s = 10.0;
  // The lift test fails (the grasp slips): open, retreat, reach again from a
  // new direction, at most max_attempts reaches in all.
  bool retry_on_slip = true;
  std::uint32_t max_attempts = 10;
};

struct UserBehaviour {
  ReachStyle reach = ReachStyle::steady;
  HumanReachBehaviour human;
  double speed_m_per_s = 0.05;      // along the approach and toward the grasp
  double turn_rad_per_s = 0.5;      // wrist rotation toward the planned grasp
  double start_distance_m = 0.30;   // from the object's centre of mass
  double min_distance_m = 0.06;     // never closer than this along a bare approach
  double approach_timeout_s = 8.0;  // no pre-shape by then: next approach direction
  // Tight on purpose: the simulation does not push the object when the palm
  // meets it, and the lift test rejects more than 1 mm of initial penetration.
  double grasp_tolerance_m = 0.0005;
  // "close" only once the fingers show the pre-shape: every DOF within this
  // of the selected grasp's pre-grasp posture (or still for 0.5 s). DOFs
  // that do not close (spread, abduction, the Robonaut's wrist and palm
  // cup) stay where "close" finds them: at 0.05 rad the Robonaut closed on
  // the sphere with its wrist 0.003 rad off the plan and dropped it
  // (10.2 mm, 14.6 deg; seed 1, from the side), at 0.002 it holds.
  double preshape_tolerance_rad = 0.002;
  // The wrist's angle to the planned grasp at "close", as tight as the
  // position: 0.002 rad moves a fingertip 17 cm from the wrist (the human
  // hand's reach) by 0.34 mm. At 0.05 rad (2.9 deg, up to 8.5 mm at the
  // fingertips) the executed grasp was another grasp: the DLR hand dropped
  // box, capsule and glass grasps the planner's own posture held (seed 1).
  double grasp_tolerance_rad = 0.002;
  double reach_timeout_s = 8.0;  // pre-shape shown but grasp not reached: give up this one
  bool lift = true;
  double lift_height_m = 0.10;
  double hold_before_lift_s = 0.3;
  // Soak: repeated approach / close / (lift) / open cycles.
  std::uint32_t cycles = 1;
  double open_wait_s = 0.5;  // after "open", before retreating
  // The recovery gesture (the configuration's recovery.open_presses "open"
  // presses within recovery.within_s) at these times after arming.
  std::vector<double> recovery_gestures_at_s;
  ArmLag arm_lag;
  // true: the user aligns the hand the controller shows (its wrist estimate)
  // with the planned grasp, as the paper's user does on screen, so a drifting
  // tracker is corrected for; false: the true wrist with the planned grasp.
  bool follows_display = false;
};

// What the planner's output looks like after corrupt_at_s, injected behind
// the planner service (between the planner and the RT loop).
enum class PlannerCorruption : std::uint8_t { nan, inf, huge, out_of_range };

struct PlannerWork {
  // Lockstep: one deterministic planner slice every slice_s of simulated time
  // (unset: the configuration's planner.slice_s).
  std::optional<double> slice_s;
  std::uint32_t stage1_steps_per_slice = 2000;
  std::uint32_t tests_per_slice = 6;
  // Faults: from corrupt_at_s every snapshot the loop gets has its postures
  // (and wrist poses, for nan/inf) replaced; from stall_at_s the loop gets
  // no new snapshot (its heartbeat stops).
  std::optional<double> corrupt_at_s;
  PlannerCorruption corrupt_with = PlannerCorruption::nan;
  std::optional<double> stall_at_s;
};

struct TrackerFaults {
  double position_noise_m = 0.0;
  double angle_noise_rad = 0.0;
  double byte_drop_probability = 0.0;
  // Imperfect wrist input (FlockTrackerConfig has their meaning).
  double drift_m_per_s = 0.0;
  double dropout_rate_hz = 0.0;
  double max_dropout_s = 0.2;
  std::vector<std::array<double, 2>> silences_s;  // [start, end) in simulated seconds
  std::vector<std::array<double, 2>> garbage_s;   // random bytes before each record
  // The host reads at wrong_baud_ratio times the tracker's baud rate.
  std::vector<std::array<double, 2>> wrong_baud_s;
  double wrong_baud_ratio = 12.0;  // 115200 read as 9600 baud sent: the factory setting
};

struct CanFaults {
  std::optional<double> puck_silent_at_s;
  std::uint32_t silent_puck = 1;  // 0..3 = F1, F2, F3, spread
  std::optional<double> bus_off_at_s;
  std::optional<double> puck_back_at_s;      // the silent puck answers again
  std::optional<double> bus_recovered_at_s;  // the bus is error-active again
  // A slow puck: from puck_late_at_s its replies come late_reply_s late.
  std::optional<double> puck_late_at_s;
  std::uint32_t late_puck = 0;
  double late_reply_s = 0.008;
  std::optional<double> error_passive_at_s;  // the host's controller goes error-passive
  // A burst of error frames: error_burst_count warning / active transitions,
  // one per millisecond.
  std::optional<double> error_burst_at_s;
  std::uint32_t error_burst_count = 20;
  // Frames from IDs no hand puck uses (other nodes, other groups, extended
  // and remote frames), one per millisecond.
  std::optional<double> foreign_frames_at_s;
  std::uint32_t foreign_frame_count = 200;
  // An RT overrun burst (realtime sessions): from send_stall_at_s the host's
  // CAN send of the position request blocks send_stall_s, in
  // send_stall_cycles consecutive RT cycles (as a kernel TX queue that
  // stops draining would). In lockstep the stall costs no simulated time.
  std::optional<double> send_stall_at_s;
  double send_stall_s = 0.005;
  std::uint32_t send_stall_cycles = 10;
};

struct Expectations {
  std::optional<bool> grasp_held;
  std::optional<double> max_time_to_first_preshape_s;
  std::optional<double> max_time_to_close_s;
  std::optional<std::string> lifecycle;     // armed, fault, ...
  std::optional<std::string> fault_reason;  // actuator_not_answering, ...
  std::optional<std::uint64_t> min_close_refused;
  std::optional<std::uint64_t> max_allocations_after_arm;
  std::optional<std::uint64_t> max_overruns;
  std::optional<std::uint32_t> max_target_changes_per_s;  // flicker bound (SessionResult)
  std::optional<std::uint32_t> min_grasps_held;           // soak: cycles whose lift held
  std::optional<bool> motors_stopped;                     // every answering puck idle at the end
  // Simulated motors: at least this many DOFs closed onto the object and
  // stopped there (the fingers closed on it, whether or not the grasp held).
  std::optional<std::uint32_t> min_dofs_stopped_on_object;
  std::optional<std::uint64_t> recoveries;          // faults cleared by the user's gesture
  std::optional<std::uint64_t> recoveries_refused;  // gestures refused (device still lost)
  // Measured on the bus (CAN hands): from the first injected fault to the
  // last motion command, at most this long.
  std::optional<double> max_reaction_s;
  // The process's resident memory may grow at most this much after
  // rss_warm_up_s of armed time (a leak check for long runs).
  std::optional<double> max_rss_growth_kib;
  double rss_warm_up_s = 60.0;
};

// The controller itself comes from handctl's configuration file
// (firmware/config/handctl.yaml unless --config); a scenario only overrides
// keys of it: hand, object and rate_hz are short for hand.model, object.mesh
// and rt.rate_hz, seed sets planner.seed, and `controller:` holds any other
// keys in the configuration's own layout (validated by the same parser).
struct Scenario {
  std::string name = "default";
  std::string source = "(built in)";  // file it came from, for messages
  std::string hand;                   // empty: the configuration's hand.model
  std::string object;                 // empty: the configuration's object.mesh
  std::vector<std::array<double, 3>> approaches_from{{0.0, 0.0, 1.0}};
  std::uint64_t seed = 1;
  double duration_s = 40.0;       // simulated time limit
  std::optional<double> rate_hz;  // unset: the configuration's rt.rate_hz
  // The file's text when it has a `controller:` overlay (parsed again by
  // the configuration parser, so its errors name this file and line).
  std::string controller_overlay_text;
  UserBehaviour user;
  // The user's posture channel (posture_channel: in the file); set, it also
  // turns the controller's posture_channel.enabled on.
  std::optional<PostureChannelScript> posture_channel;
  PlannerWork planner;
  TrackerFaults tracker;
  CanFaults can;
  Expectations expect;
};

// Barrett hand on the built-in cylinder from above (then the sides);
// expected to grasp and hold.
Scenario default_scenario();

}  // namespace sim
