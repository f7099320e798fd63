// Writes the HTML report from a session's recording; see sim/html_report.hpp
// for the data it holds. Internal to sim_session.
#pragma once

#include <string>

#include "planner/models/hand_model.hpp"
#include "planner/models/object_model.hpp"
#include "sim/html_report.hpp"
#include "sim/session_recording.hpp"
#include "sim/session_result.hpp"

namespace sim::detail {

// Throws std::runtime_error naming the file when it cannot be written, or
// when this build has no report page (HAND_HTML_REPORT=OFF).
void write_html_report(const std::string& path, const SessionRecording& recording,
                       const SessionResult& result, const planner::models::HandModel& hand,
                       const planner::models::ObjectModel& object);

}  // namespace sim::detail
