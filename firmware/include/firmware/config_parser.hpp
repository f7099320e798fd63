// Reads handctl's YAML configuration into a validated ControllerConfig.
// A bad file gives one error naming the file, the key (dotted path, e.g.
// "hand.dofs[1].max_rad"), the line and the problem. Unknown keys are errors,
// so a misspelt key is never silently ignored. Configuration time only.
#pragma once

#include <optional>
#include <span>
#include <string>
#include <string_view>

#include "firmware/controller_config.hpp"

namespace firmware {

struct ConfigError {
  std::string source;   // file name, or what the caller called the text
  std::string key;      // dotted path of the offending key ("" for the whole document)
  int line = 0;         // 1-based, 0 when unknown
  std::string problem;  // what is wrong and what is expected

  // "handctl.yaml:12: key 'rt.rate_hz': must be a number in [1, 10000], got 'fast'"
  std::string message() const;
};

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
