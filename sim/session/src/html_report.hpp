// Writes the HTML report of a handsim session from its recording (the data
// of firmware/recording_report.hpp, kind "session", program "handsim").
// Internal to sim_session.
#pragma once

#include <string>

#include "firmware/session_recording.hpp"
#include "planner/models/hand_model.hpp"
#include "planner/models/object_model.hpp"
#include "sim/session_result.hpp"

namespace sim::detail {

// Throws std::runtime_error naming the file when it cannot be written, or
// when this build has no report page (HAND_HTML_REPORT=OFF).
void write_html_report(const std::string& path, const firmware::SessionRecording& recording,
                       const SessionResult& result, const planner::models::HandModel& hand,
                       const planner::models::ObjectModel& object);

}  // namespace sim::detail
