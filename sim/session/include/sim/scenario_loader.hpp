// Reads a handsim scenario from YAML (README "Scenario format") through the
// project's checked YAML reader. Unknown keys are errors, so a misspelt key
// is never silently ignored; every error names the file, the line, the key
// (dotted path) and the problem in the reader's one format:
// "fault.yaml:4: key 'user.speed_m_per_s': must be in [0.001, 1], got -1".
// Configuration time only.
#pragma once

#include <string>
#include <string_view>

#include "planner/yaml/yaml_error.hpp"
#include "sim/scenario.hpp"

namespace sim {

// The reader's error: source(), line(), key(), problem(); what() is the message.
using ScenarioError = planner::yaml::Error;

Scenario parse_scenario(std::string_view yaml_text, const std::string& source_name);
Scenario load_scenario_file(const std::string& path);

}  // namespace sim
