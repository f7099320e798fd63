// The controller configuration of a handsim session: handctl's configuration
// file (firmware/config/handctl.yaml unless --config) with the scenario's keys
// laid over it (its hand/object/rate_hz/seed short forms, then its
// `controller:` mapping), validated by firmware's parser. No controller
// figure is restated here. Internal to sim_session.
#pragma once

#include <stdexcept>
#include <string>

#include "firmware/controller_config.hpp"
#include "sim/scenario.hpp"

namespace sim::detail {

class ConfigurationError : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

// The source tree's firmware/config/handctl.yaml when it exists, else the
// installed /etc/handctl/handctl.yaml.
std::string default_config_path();

// Throws ConfigurationError with the parser's message (file, line, key,
// problem). lockstep: the planner runs the scenario's fixed work per slice.
firmware::ControllerConfig session_config(const Scenario& scenario, const std::string& config_path,
                                          bool lockstep);

}  // namespace sim::detail
