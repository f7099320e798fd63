// The outputs of a session: the JSON report (the controller's keys from
// firmware::controller_report_json, as handctl run writes them, plus the
// session's: grasp, lift test, user, scenario), the readable summary, and
// the check of the scenario's expectations that decides handsim's exit status.
#pragma once

#include <string>
#include <vector>

#include "sim/scenario.hpp"
#include "sim/session_result.hpp"

namespace sim {

// Fills result.failed_expectations; returns true when every expectation held.
bool check_expectations(const Expectations& expect, SessionResult& result);

std::string report_json(const SessionResult& result);
std::string summary_text(const SessionResult& result);

}  // namespace sim
