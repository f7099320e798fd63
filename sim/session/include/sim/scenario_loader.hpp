// Reads a handsim scenario from YAML (README "Scenario format"). Unknown keys
// are errors, so a misspelt key is never silently ignored; every error names
// the file, the key (dotted path) and the problem. Configuration time only.
#pragma once

#include <stdexcept>
#include <string>
#include <string_view>

#include "sim/scenario.hpp"

namespace sim {

class ScenarioError : public std::runtime_error {
 public:
  ScenarioError(std::string file, std::string key, std::string problem);
  const std::string& file() const noexcept { return file_; }
  const std::string& key() const noexcept { return key_; }
  const std::string& problem() const noexcept { return problem_; }

 private:
  std::string file_;
  std::string key_;
  std::string problem_;
};

Scenario parse_scenario(std::string_view yaml_text, const std::string& source_name);
Scenario load_scenario_file(const std::string& path);

}  // namespace sim
