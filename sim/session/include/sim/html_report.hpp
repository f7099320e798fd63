// The self-contained HTML report of a handsim session (issue 17): the page
// template of sim/report/ (three.js replay, uPlot plots, bundled and
// inlined) with the session's data as JSON in it, so the file opens by
// double-click with no network and no server.
//
// The data (format "hand-report", version 1, kind "session"; read and
// checked by sim/report/web/session_data.js):
//   session   scenario, hand, object, mode
//   summary   {text: the text summary, report: the JSON report}
//   scene     object, obstacles, links: {name, positions (m), indices};
//             links in their own frame, the rest in the object frame
//   replay    t (s from arming), wrist (xyz per frame), links (xyz + quaternion
//             xyzw per link per frame, object frame), state (index into
//             states), ghosts (indices into solutions per frame, best first)
//   solutions {id, epsilon, links (xyz + xyzw per link)} at their pre-shapes
//   grasp     contacts at the executed grasp: position_m, normal (into the
//             object), friction; absent when no grasp was lifted
//   plots     on the replay's time base t: state, distance_m, dofs_measured_rad
//             and dofs_setpoint_rad (one list per DOF), solutions,
//             best_epsilon, closings_per_s, can_load; null is a gap
//   histograms wake_latency and compute of every RT cycle: bins_us (lower
//             edge), counts (non-empty bins), p99_us, p999_us, max_us, count
// A session is sampled every 20 ms, or every duration / kMaxReportFrames s
// when longer (sim/session_recording.hpp); the histograms stay full rate.
#pragma once

#include <cstddef>
#include <string>

namespace sim {

inline constexpr std::size_t kMaxReportFrames = 6000;

// Before a session: throws std::invalid_argument naming the file when this
// build has no report page (HAND_HTML_REPORT=OFF) or the file cannot be
// created, so a long session never runs for a report it cannot write.
void check_html_report_path(const std::string& path);

}  // namespace sim
