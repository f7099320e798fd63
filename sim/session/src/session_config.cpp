// The configuration file plus the scenario's overlays; see the header.
#include "session_config.hpp"

#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <vector>

#include "firmware/config_parser.hpp"

namespace sim::detail {

namespace {

// The scenario's short forms, in the configuration's layout.
std::string short_form_overlay(const Scenario& scenario) {
  YAML::Node overlay(YAML::NodeType::Map);
  if (!scenario.hand.empty()) {
    overlay["hand"]["model"] = scenario.hand;
  }
  if (!scenario.object.empty()) {
    overlay["object"]["mesh"] = scenario.object;
  }
  if (scenario.rate_hz) {
    overlay["rt"]["rate_hz"] = *scenario.rate_hz;
  }
  overlay["planner"]["seed"] = scenario.seed;
  if (scenario.posture_channel) {
    overlay["posture_channel"]["enabled"] = true;
  }
  if (scenario.planner.slice_s) {
    overlay["planner"]["slice_s"] = *scenario.planner.slice_s;
  }
  YAML::Emitter out;
  out << overlay;
  return out.c_str();
}

}  // namespace

std::string default_config_path() {
  const std::filesystem::path source_tree(HAND_SOURCE_CONFIG);
  std::error_code error;
  if (std::filesystem::exists(source_tree, error)) {
    return source_tree.string();
  }
  return "/etc/handctl/handctl.yaml";
}

firmware::ControllerConfig session_config(const Scenario& scenario, const std::string& config_path,
                                          bool lockstep) {
  std::vector<firmware::ConfigOverlay> overlays;
  overlays.push_back({short_form_overlay(scenario), scenario.source, "", false});
  if (!scenario.controller_overlay_text.empty()) {
    overlays.push_back({scenario.controller_overlay_text, scenario.source, "controller"});
  }
  const firmware::ConfigResult loaded = firmware::load_config_file(
      config_path.empty() ? default_config_path() : config_path, overlays);
  if (!loaded.ok()) {
    throw ConfigurationError(loaded.error.message());
  }
  firmware::ControllerConfig config = *loaded.config;
  if (lockstep) {
    config.planner.lockstep = firmware::PlannerSettings::LockstepWork{
        scenario.planner.stage1_steps_per_slice, scenario.planner.tests_per_slice};
  }
  return config;
}

}  // namespace sim::detail
