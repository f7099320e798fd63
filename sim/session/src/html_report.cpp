// The HTML report of a handsim session; see html_report.hpp.
#include "html_report.hpp"

#include <nlohmann/json.hpp>

#include "firmware/recording_report.hpp"
#include "planner/report/report_data.hpp"
#include "sim/session_report.hpp"

namespace sim::detail {

void write_html_report(const std::string& path, const firmware::SessionRecording& recording,
                       const SessionResult& result, const planner::models::HandModel& hand,
                       const planner::models::ObjectModel& object) {
  nlohmann::json data = firmware::recording_report_json(recording, hand, object, result.has_can);
  data["kind"] = "session";
  data["session"] = {{"program", "handsim"},
                     {"scenario", result.scenario},
                     {"hand", result.hand},
                     {"object", result.object},
                     {"mode", result.mode}};
  data["summary"] = {{"text", summary_text(result)},
                     {"report", nlohmann::json::parse(report_json(result))}};
  planner::report::write_page(path, data);
}

}  // namespace sim::detail
