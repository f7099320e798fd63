// What the RT loop reports about itself every cycle, published through a
// LatestValueBox so the status line and the report never touch RT state.
#pragma once

#include <array>
#include <cstdint>

#include "firmware/hand_limits.hpp"
#include "firmware/interaction.hpp"
#include "firmware/lifecycle.hpp"
#include "firmware/ports/hand_actuator.hpp"
#include "firmware/ports/wrist_tracker.hpp"
#include "firmware/posture_channel.hpp"
#include "hal/clock.hpp"
#include "planner/online/solution_snapshot.hpp"

namespace firmware {

struct ControlTelemetry {
  std::uint64_t cycle = 0;
  hal::TimeNs time_ns = 0;
  LifecycleState lifecycle = LifecycleState::unconfigured;
  InteractionState interaction = InteractionState::approach;
  ActuatorHealth actuator_health = ActuatorHealth::ok;
  bool tracker_ok = false;
  bool planner_seen = false;     // a snapshot has arrived at least once
  bool planner_stalled = false;  // its heartbeat is older than the stall time
  std::uint32_t solution_count = 0;
  bool has_selection = false;
  std::uint64_t selected_solution_id = 0;
  double selected_distance = 0.0;           // the reference's approach distance (1 = cut-off)
  double selected_translation_m = 0.0;      // wrist to the selected grasp
  std::int64_t last_close_latency_ns = -1;  // input event time to close command sent
  std::uint64_t close_commands = 0;
  std::uint64_t close_refused = 0;
  std::uint64_t rejected_targets = 0;
  std::uint64_t rejected_solutions = 0;  // unusable planner solutions (interaction)
  std::uint64_t actuator_command_failures = 0;
  std::uint64_t recoveries = 0;          // faults cleared and re-armed by the user's gesture
  std::uint64_t recoveries_refused = 0;  // gestures while the failed device was still lost
  TrackerCounters tracker;
  // What the loop saw and commanded, for the session report: the hand pose
  // in the object frame from the newest valid tracker sample, the motors'
  // measured DOF angles (dof_count 0 before any feedback), and the position
  // setpoints the envelope sent this cycle (NaN when none was sent: the
  // hand closing or holding on its own, or not armed).
  bool has_hand_pose = false;
  planner::online::RowMajorPose X_ObjectHand = planner::online::kIdentityPose;
  // The wrist input's noise as the wrist filter estimates it (per axis).
  double wrist_noise_m = 0.0;
  double wrist_noise_rad = 0.0;
  // The user's posture wish this cycle and the channels' counters
  // (posture_channel.hpp; all zero with the channels off).
  planner::online::PostureWish posture_wish{};
  PostureChannelCounters posture_channel{};
  std::uint32_t dof_count = 0;
  std::array<double, kMaxHandDofs> measured_rad{};
  std::array<double, kMaxHandDofs> setpoint_rad{};
  std::uint64_t overruns = 0;        // filled by the periodic driver
  std::int64_t last_compute_ns = 0;  // filled by the periodic driver
  std::int64_t max_compute_ns = 0;   // filled by the periodic driver
};

}  // namespace firmware
