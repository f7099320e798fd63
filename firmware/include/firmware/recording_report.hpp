// The data of a session's self-contained HTML report (issue 17), handsim's
// and handctl's alike, from a SessionRecording: the page template of
// planner/report/ (three.js replay, uPlot plots, bundled and inlined) gets
// it as JSON, so the file opens by double-click with no network and no
// server.
//
// The data (format "hand-report", version 1, kind "session"; read and
// checked by planner/report/web/session_data.js):
//   session   program (handsim or handctl), scenario, hand, object, mode
//   summary   {text: the text summary, report: the JSON report}
//   scene     object, obstacles, links: {name, positions (m), indices};
//             links in their own frame, the rest in the object frame
//   replay    t (s from arming), wrist (xyz per frame), links (xyz + quaternion
//             xyzw per link per frame, object frame), state (index into
//             states), ghosts (indices into solutions per frame, best first)
//   solutions {id, epsilon, links (xyz + xyzw per link)} at their pre-shapes
//   grasp     contacts at the executed grasp: position_m, normal (into the
//             object), friction; absent when no grasp was executed
//   plots     on the replay's time base t: state, distance_m, dofs_measured_rad
//             and dofs_setpoint_rad (one list per DOF), solutions,
//             best_epsilon, closings_per_s, can_load; null is a gap
//   histograms wake_latency and compute of every RT cycle: bins_us (lower
//             edge), counts (non-empty bins), p99_us, p999_us, max_us, count
// The writers (sim/session's html_report, handctl run) add kind, session
// and summary.
#pragma once

#include <nlohmann/json.hpp>

#include "firmware/session_recording.hpp"
#include "planner/models/hand_model.hpp"
#include "planner/models/object_model.hpp"

namespace firmware {

// Everything but kind, session and summary. has_can: the samples' can_bits
// count a bus's traffic (else can_load is all gaps). Throws
// std::runtime_error when the recording has no frame or a recorded posture
// does not fit the hand model. Report time only.
nlohmann::json recording_report_json(const SessionRecording& recording,
                                     const planner::models::HandModel& hand,
                                     const planner::models::ObjectModel& object, bool has_can);

}  // namespace firmware
