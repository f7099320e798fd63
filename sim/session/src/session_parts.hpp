// What the lockstep and the realtime session runners share: the arming time,
// the report's scenario fields and its controller and planner outcome, the
// simulated world's placement, the tracker's configuration from the
// scenario, the user's view of the planner's solutions, and the lift test of
// an executed grasp. Internal to sim_session.
#pragma once

#include <cmath>
#include <cstdint>
#include <vector>

#include "firmware/controller_config.hpp"
#include "firmware/controller_report.hpp"
#include "firmware/interaction.hpp"
#include "firmware/lifecycle.hpp"
#include "firmware/telemetry.hpp"
#include "hal/clock.hpp"
#include "hal/time_units.hpp"
#include "planner/closing/lift_test.hpp"
#include "planner/models/hand_model.hpp"
#include "planner/models/object_model.hpp"
#include "planner/online/planner_counters.hpp"
#include "planner/online/solution_snapshot.hpp"
#include "sim/flock_tracker_simulator.hpp"
#include "sim/scenario.hpp"
#include "sim/scripted_user.hpp"
#include "sim/session_result.hpp"
#include "sim/simulated_hand_rig.hpp"

namespace sim::detail {

inline constexpr hal::TimeNs kNsPerS = 1'000'000'000;
// Devices are brought up (Barrett wake-up and HI, Flock RTS reset: about 3.5 s
// of simulated time) before this; the loop arms here, so scenario times (fault
// injection, tracker silences) are counted from a fixed point.
inline constexpr hal::TimeNs kArmTimeNs = 6 * kNsPerS;

inline hal::TimeNs to_ns(double seconds) {
  return hal::seconds_to_ns(seconds);
}
inline double to_s(hal::TimeNs ns) {
  return hal::ns_to_seconds(ns);
}

// A report with the scenario's name, the hand, object, seed and rate filled in.
SessionResult start_result(const Scenario& scenario, const firmware::ControllerConfig& config,
                           const char* mode);

// The controller's report (RT figures, where the controller ended, what the
// planner did, CAN and tracker counters) into the session's result.
void record_controller(SessionResult& result, const firmware::ControllerReport& report);

// The object where its model puts it, the transmitter beside it, the sensor
// and the hand mounted on the wrist as the configuration says.
UserWorld make_world(const planner::models::HandModel& hand,
                     const planner::models::ObjectModel& object,
                     const firmware::ControllerConfig& config);

FlockTrackerConfig tracker_config_for(const Scenario& scenario);

std::vector<planner::Vector3> approach_directions(const Scenario& scenario);

// Throws std::runtime_error when the scenario injects CAN faults into a hand
// without a CAN model.
void check_faults_fit(const Scenario& scenario, const SimulatedHandRig& rig);

const planner::online::GraspSolution* find_solution(
    const planner::online::SolutionSnapshot& snapshot, std::uint64_t id);

LiftOutcome lift_outcome(const planner::closing::LiftTestResult& result);

// The first "close": what was planned, how far the wrist was from it.
// The posture wish at the first "close" (none with the channel off) and
// the executed grasp's amplitudes.
void record_posture_at_close(SessionResult& result, const firmware::ControlTelemetry& telemetry,
                             const planner::online::GraspSolution& executed);
void record_close(SessionResult& result, hal::TimeNs now_ns, const ScriptedUser& user,
                  planner::online::GraspSolution& executed);

// After a lift: did the object come along? The lift test of planner/closing
// at the executed grasp: the true wrist pose at the close and the simulated
// hand's final joint angles (breakaway included).
void record_lift(SessionResult& result, planner::closing::LiftTest& lift_test,
                 const planner::models::HandModel& hand, const planner::Pose& grasp_X_ObjectHand,
                 const HandPosture& posture, bool controller_holding,
                 const planner::online::GraspSolution& executed,
                 std::optional<std::uint32_t> dofs_stopped_on_object);

// From the bus analyser's figures: the reaction time to the first injected
// fault and the times around it, from arming.
void record_reaction(SessionResult& result);

}  // namespace sim::detail
