// Reads handctl's YAML configuration into a validated ControllerConfig,
// through the project's checked YAML reader (planner/yaml/checked_yaml.hpp).
// A bad file gives one error naming the file, the key (dotted path, e.g.
// "hand.dofs[1].max_rad"), the line and the problem, in the reader's one
// format. Unknown keys are errors, so a misspelt key is never silently
// ignored. Poses are {xyz: [..], rpy: [..]}. Configuration time only.
#pragma once

#include <optional>
#include <span>
#include <string>
#include <string_view>

#include "firmware/controller_config.hpp"
#include "planner/yaml/yaml_error.hpp"

namespace firmware {

// source, key, line, problem; message() is
// "handctl.yaml:12: key 'rt.rate_hz': must be a number, got 'fast'".
using ConfigError = planner::yaml::ErrorInfo;

struct ConfigResult {
  std::optional<ControllerConfig> config;
  ConfigError error;  // meaningful when config is empty
  bool ok() const noexcept { return config.has_value(); }
};

// Keys laid over the configuration before it is validated (handsim's
// scenarios): mappings merge key by key, anything else replaces. An error in
// a key the overlay set names the overlay's source and line.
struct ConfigOverlay {
  std::string yaml_text;
  std::string source;     // file name, for messages
  std::string root_key;   // the overlay is this top-level key's value; "" = the whole text
  bool has_lines = true;  // false: generated text, its line numbers mean nothing
};

ConfigResult parse_config(std::string_view yaml_text, std::string_view source_name,
                          std::span<const ConfigOverlay> overlays = {});

ConfigResult load_config_file(const std::string& path,
                              std::span<const ConfigOverlay> overlays = {});

}  // namespace firmware
