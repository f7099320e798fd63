// YAML -> ControllerConfig through the checked reader (planner/yaml), whose
// Error is turned into a ConfigError here. Exceptions are used inside
// (configuration time, never the RT path).
#include "firmware/config_parser.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cstdint>
#include <fstream>
#include <limits>
#include <sstream>
#include <utility>
#include <vector>

#include "firmware/key_names.hpp"
#include "planner/yaml/checked_yaml.hpp"

namespace firmware {

namespace {

using planner::yaml::Value;

DofConfig parse_dof(const Value& node) {
  node.only_keys({"name", "min_rad", "max_rad", "open_rad", "opens_with_distance",
                  "max_velocity_rad_s", "max_acceleration_rad_s2", "max_step_rad"});
  constexpr double kAngleBound = 2.0 * 3.14159265358979323846;
  DofConfig dof;
  dof.name = node["name"].text();
  dof.limits.min_rad = node["min_rad"].number(-kAngleBound, kAngleBound);
  const Value max_node = node["max_rad"];
  dof.limits.max_rad = max_node.number(-kAngleBound, kAngleBound);
  if (dof.limits.max_rad <= dof.limits.min_rad) {
    max_node.fail("must be greater than min_rad");
  }
  dof.open_rad = node["open_rad"].number(dof.limits.min_rad, dof.limits.max_rad);
  dof.opens_with_distance = node["opens_with_distance"].boolean_or(true);
  dof.limits.max_velocity_rad_s = node["max_velocity_rad_s"].number(1e-3, 100.0);
  dof.limits.max_acceleration_rad_s2 = node["max_acceleration_rad_s2"].number(1e-3, 1e4);
  dof.limits.max_step_rad = node["max_step_rad"].number(1e-6, 1.0);
  return dof;
}

void parse_hand(const Value& hand, ControllerConfig& config) {
  hand.only_keys(
      {"model", "models_dir", "close_torque_nm", "max_close_torque_nm", "X_WristHand", "dofs"});
  config.hand_model = hand["model"].text();
  config.models_dir = hand["models_dir"].text_or(config.models_dir);
  config.mounting.X_WristHand = hand["X_WristHand"].pose_or_identity();
  for (const Value& dof : hand["dofs"].items(1, kMaxHandDofs, "DOF descriptions")) {
    config.dofs.push_back(parse_dof(dof));
  }
  config.max_close_torque_nm = hand["max_close_torque_nm"].number(0.0, 100.0);
  const Value torque = hand["close_torque_nm"];
  config.close_torque_nm = torque.number(0.0, 100.0);
  if (config.close_torque_nm > config.max_close_torque_nm) {
    torque.fail("must not exceed hand.max_close_torque_nm");
  }
}

void parse_tracker_filter(const Value& filter, WristFilterConfig& f) {
  filter.only_keys({"enabled", "acceleration_density_m2_per_s3",
                    "angular_acceleration_density_rad2_per_s3", "noise_time_constant_s",
                    "max_gap_s"});
  f.enabled = filter["enabled"].boolean_or(f.enabled);
  f.acceleration_density_m2_per_s3 = filter["acceleration_density_m2_per_s3"].number_or(
      f.acceleration_density_m2_per_s3, 1e-3, 1e3);
  f.angular_acceleration_density_rad2_per_s3 =
      filter["angular_acceleration_density_rad2_per_s3"].number_or(
          f.angular_acceleration_density_rad2_per_s3, 1e-3, 1e4);
  f.noise_time_constant_s =
      filter["noise_time_constant_s"].number_or(f.noise_time_constant_s, 0.01, 60.0);
  f.max_gap_s = filter["max_gap_s"].number_or(f.max_gap_s, 0.001, 10.0);
}

void parse_tracker(const Value& tracker, ControllerConfig& config) {
  tracker.only_keys({"port", "baud", "format", "range_in", "X_SensorWrist", "filter"});
  config.tracker.port = tracker["port"].text();
  if (const Value baud = tracker["baud"]) {
    const std::int64_t value = baud.integer(2400, 115200);
    if (value != 2400 && value != 4800 && value != 9600 && value != 19200 && value != 38400 &&
        value != 57600 && value != 115200) {
      baud.fail("must be a Flock of Birds rate (2400 ... 115200)");
    }
    config.tracker.baud = static_cast<std::uint32_t>(value);
  }
  config.tracker.format =
      tracker["format"].one_of_or(config.tracker.format, {"position-angles", "position-matrix"});
  if (const Value range = tracker["range_in"]) {
    config.tracker.range_in = range.number(36, 144);
    if (config.tracker.range_in != 36 && config.tracker.range_in != 72 &&
        config.tracker.range_in != 144) {
      range.fail("must be 36, 72 or 144 (inches)");
    }
  }
  config.mounting.X_SensorWrist = tracker["X_SensorWrist"].pose_or_identity();
  if (const Value filter = tracker["filter"]) {
    parse_tracker_filter(filter, config.tracker.filter);
  }
}

void parse_threads(const Value& threads, ControllerConfig& config) {
  threads.only_keys({"rt_loop", "planner_stage1", "planner_stage2_tester", "logger"});
  for (const std::string_view name :
       {"rt_loop", "planner_stage1", "planner_stage2_tester", "logger"}) {
    const Value spec_node = threads[name];
    const auto role = thread_role_from_key(name);
    if (!spec_node || !role) {
      continue;
    }
    spec_node.only_keys({"policy", "priority", "cpu", "stack_kib"});
    ThreadSpec& spec = config.threads[static_cast<std::size_t>(*role)];
    if (const Value policy = spec_node["policy"]) {
      spec.policy = policy.one_of({"fifo", "other"}) == "fifo" ? SchedulingPolicy::fifo
                                                               : SchedulingPolicy::other;
    }
    spec.priority = static_cast<int>(spec_node["priority"].integer_or(spec.priority, 0, 99));
    spec.cpu = static_cast<int>(spec_node["cpu"].integer_or(spec.cpu, -1, 1023));
    if (const Value stack = spec_node["stack_kib"]) {
      spec.stack_bytes = static_cast<std::size_t>(stack.integer(64, 65536)) * 1024;
    }
    if (spec.policy == SchedulingPolicy::fifo && (spec.priority < 1 || spec.priority > 99)) {
      spec_node["priority"].fail("must be in [1, 99] for policy fifo");
    }
  }
}

void parse_input(const Value& input, ControllerConfig& config) {
  input.only_keys({"device", "close_key", "open_key"});
  config.input.device = input["device"].text();
  config.input.close_key = input["close_key"].text_or(config.input.close_key);
  config.input.open_key = input["open_key"].text_or(config.input.open_key);
  for (const char* name : {"close_key", "open_key"}) {
    const std::string& value =
        std::string(name) == "close_key" ? config.input.close_key : config.input.open_key;
    if (!key_code_from_name(value)) {
      input[name].fail("unknown key name '" + value +
                       "' (use a linux input name such as KEY_C or BTN_0)");
    }
  }
  if (config.input.close_key == config.input.open_key) {
    input["open_key"].fail("must differ from input.close_key");
  }
}

void parse_posture_channel(const Value& node, PostureChannelConfig& p) {
  node.only_keys({"enabled", "device", "channels", "stale_after_s", "smoothing_time_constant_s",
                  "max_rate_per_s", "planner_weight", "selection_weight"});
  p.enabled = node["enabled"].boolean_or(p.enabled);
  p.device = node["device"].text_or(p.device);
  if (const Value channels = node["channels"]) {
    const std::vector<Value> items = channels.items(1, hal::kMaxPostureChannels, "channels");
    p.channel_count = static_cast<std::uint32_t>(items.size());
    for (std::size_t c = 0; c < items.size(); ++c) {
      const Value& item = items[c];
      item.only_keys({"axis", "eigengrasp", "amplitude_at_0", "amplitude_at_1"});
      PostureChannelMapping& mapping = p.channels[c];
      mapping.axis = item["axis"].text_or(mapping.axis);
      if (!abs_axis_code_from_name(mapping.axis)) {
        item["axis"].fail("unknown axis name '" + mapping.axis +
                          "' (use a linux absolute axis name such as ABS_Z or ABS_GAS)");
      }
      mapping.eigengrasp = static_cast<std::uint32_t>(item["eigengrasp"].integer_or(
          mapping.eigengrasp, 0, planner::online::kMaxSolutionAmplitudes - 1));
      mapping.amplitude_at_0 = item["amplitude_at_0"].number_or(mapping.amplitude_at_0, -100, 100);
      mapping.amplitude_at_1 = item["amplitude_at_1"].number_or(mapping.amplitude_at_1, -100, 100);
    }
  }
  p.stale_after_s = node["stale_after_s"].number_or(p.stale_after_s, 0.001, 10.0);
  p.smoothing_time_constant_s =
      node["smoothing_time_constant_s"].number_or(p.smoothing_time_constant_s, 0.0, 10.0);
  p.max_rate_per_s = node["max_rate_per_s"].number_or(p.max_rate_per_s, 0.0, 1000.0);
  p.planner_weight = node["planner_weight"].number_or(p.planner_weight, 0.0, 100.0);
  p.selection_weight = node["selection_weight"].number_or(p.selection_weight, 0.0, 100.0);
}

void parse_watchdogs(const Value& watchdogs, WatchdogConfig& w) {
  watchdogs.only_keys({"tracker_silent_s", "planner_stall_s", "max_overruns_per_s"});
  w.tracker_silent_s = watchdogs["tracker_silent_s"].number_or(w.tracker_silent_s, 1e-3, 10.0);
  w.planner_stall_s = watchdogs["planner_stall_s"].number_or(w.planner_stall_s, 1e-2, 600.0);
  w.max_overruns_per_s = static_cast<std::uint32_t>(
      watchdogs["max_overruns_per_s"].integer_or(w.max_overruns_per_s, 0, 10000));
}

void parse_recovery(const Value& recovery, RecoveryConfig& r) {
  recovery.only_keys({"enabled", "open_presses", "within_s"});
  r.enabled = recovery["enabled"].boolean_or(r.enabled);
  r.open_presses = static_cast<std::uint32_t>(
      recovery["open_presses"].integer_or(r.open_presses, 2, RecoveryConfig::kMaxOpenPresses));
  r.within_s = recovery["within_s"].number_or(r.within_s, 0.1, 30.0);
}

void parse_interaction(const Value& interaction, InteractionParams& p) {
  interaction.only_keys({"open_distance_m", "order_tolerance_rad", "close_settle_s",
                         "close_timeout_s", "reopen_distance_m", "angle_scale_rad",
                         "lateral_scale_m", "max_distance", "hysteresis", "tie_tolerance"});
  p.open_distance_m = interaction["open_distance_m"].number_or(p.open_distance_m, 1e-3, 5);
  p.order_tolerance_rad =
      interaction["order_tolerance_rad"].number_or(p.order_tolerance_rad, 0.0, 0.5);
  p.close_settle_s = interaction["close_settle_s"].number_or(p.close_settle_s, 0.0, 10);
  p.close_timeout_s = interaction["close_timeout_s"].number_or(p.close_timeout_s, 0.01, 60);
  p.reopen_distance_m = interaction["reopen_distance_m"].number_or(p.reopen_distance_m, 0.0, 5);
  SelectionParams& s = p.selection;
  s.angle_scale_rad = interaction["angle_scale_rad"].number_or(s.angle_scale_rad, 1e-3, 4);
  s.lateral_scale_m = interaction["lateral_scale_m"].number_or(s.lateral_scale_m, 1e-4, 5);
  s.max_distance = interaction["max_distance"].number_or(s.max_distance, 0.0, 100);
  s.hysteresis = interaction["hysteresis"].number_or(s.hysteresis, 0.0, 10);
  s.tie_tolerance = interaction["tie_tolerance"].number_or(s.tie_tolerance, 0.0, 10);
}

void parse_planner(const Value& planner_node, PlannerSettings& p) {
  planner_node.only_keys({"tester_threads", "seed", "slice_s", "tester_idle_search", "hold_check"});
  p.tester_threads = static_cast<std::size_t>(planner_node["tester_threads"].integer_or(
      static_cast<std::int64_t>(p.tester_threads), 1, 64));
  p.seed = static_cast<std::uint64_t>(planner_node["seed"].integer_or(
      static_cast<std::int64_t>(p.seed), 0, std::numeric_limits<std::int32_t>::max()));
  p.slice_s = planner_node["slice_s"].number_or(p.slice_s, 1e-3, 10.0);
  p.tester_idle_search = planner_node["tester_idle_search"].boolean_or(p.tester_idle_search);
  p.hold_check = planner_node["hold_check"].boolean_or(p.hold_check);
}

ControllerConfig parse_document(const Value& root) {
  root.only_keys({"hand", "can", "tracker", "input", "object", "X_WorldTracker", "rt", "watchdogs",
                  "recovery", "interaction", "threads", "planner", "posture_channel"});
  ControllerConfig config;
  parse_hand(root["hand"], config);

  const Value can = root["can"];
  can.only_keys({"interface"});
  config.can_interface = can["interface"].text();

  parse_tracker(root["tracker"], config);
  parse_input(root["input"], config);

  const Value object = root["object"];
  object.only_keys({"mesh", "scale", "X_WorldObject"});
  config.object_mesh = object["mesh"].text();
  config.planner.object_scale = object["scale"].number_or(config.planner.object_scale, 1e-4, 1e4);
  config.mounting.X_WorldObject = object["X_WorldObject"].pose();
  config.mounting.X_WorldTracker = root["X_WorldTracker"].pose();

  if (const Value rt = root["rt"]) {
    rt.only_keys({"rate_hz"});
    config.rate_hz = rt["rate_hz"].number_or(config.rate_hz, 10.0, 10000.0);
  }
  if (const Value watchdogs = root["watchdogs"]) {
    parse_watchdogs(watchdogs, config.watchdogs);
  }
  if (const Value recovery = root["recovery"]) {
    parse_recovery(recovery, config.recovery);
  }
  if (const Value interaction = root["interaction"]) {
    parse_interaction(interaction, config.interaction);
  }
  if (const Value planner_node = root["planner"]) {
    parse_planner(planner_node, config.planner);
  }
  if (const Value threads = root["threads"]) {
    parse_threads(threads, config);
  }
  if (const Value posture = root["posture_channel"]) {
    parse_posture_channel(posture, config.posture_channel);
  }
  return config;
}

// Mappings merge key by key; anything else in `over` replaces what `base` has.
void merge_into(YAML::Node base, const YAML::Node& over) {
  for (const auto& entry : over) {
    const std::string name = entry.first.as<std::string>();
    YAML::Node existing = base[name];
    if (entry.second.IsMap() && existing && existing.IsMap()) {
      merge_into(existing, entry.second);
    } else {
      base[name] = entry.second;
    }
  }
}

// Whether the dotted key ("hand.dofs[1].max_rad") is present in `node`.
bool has_key(YAML::Node node, const std::string& key) {
  std::size_t at = 0;
  while (at < key.size()) {
    if (!node || !node.IsDefined()) {
      return false;
    }
    if (key[at] == '.') {
      ++at;
    } else if (key[at] == '[') {
      const std::size_t close = key.find(']', at);
      const std::size_t index = std::stoul(key.substr(at + 1, close - at - 1));
      if (!node.IsSequence() || index >= node.size()) {
        return false;
      }
      node = node[index];
      at = close + 1;
    } else {
      const std::size_t end = std::min(key.find('.', at), key.find('[', at));
      if (!node.IsMap()) {
        return false;
      }
      node = node[key.substr(at, end - at)];
      at = end == std::string::npos ? key.size() : end;
    }
  }
  return node && node.IsDefined();
}

struct LoadedOverlay {
  YAML::Node root;
  const ConfigOverlay* overlay;
};

}  // namespace

ConfigResult parse_config(std::string_view yaml_text, std::string_view source_name,
                          std::span<const ConfigOverlay> overlays) {
  ConfigResult result;
  const std::string source(source_name);
  std::vector<LoadedOverlay> loaded;
  try {
    YAML::Node root = planner::yaml::parse(yaml_text, source).node();
    if (!root || root.IsNull()) {
      result.error = ConfigError{source, "", 0, "the file is empty"};
      return result;
    }
    for (const ConfigOverlay& overlay : overlays) {
      const Value whole = planner::yaml::parse(overlay.yaml_text, overlay.source);
      const Value over = overlay.root_key.empty() ? whole : whole[overlay.root_key];
      if (!over || over.node().IsNull()) {
        continue;
      }
      if (!over.node().IsMap()) {
        over.fail("must be a mapping of handctl configuration keys");
      }
      if (!root.IsMap()) {
        break;  // parse_document names the file's own problem
      }
      merge_into(root, over.node());
      loaded.push_back({over.node(), &overlay});
    }
    result.config = parse_document(Value::document(root, source));
  } catch (const planner::yaml::Error& error) {
    result.error = error.info();
    // A key of the merged document: the newest overlay that set it is where
    // the problem is, under that overlay's root key.
    if (error.source() == source && !error.key().empty()) {
      for (auto it = loaded.rbegin(); it != loaded.rend(); ++it) {
        if (has_key(it->root, error.key())) {
          result.error.source = it->overlay->source;
          result.error.line = it->overlay->has_lines ? error.line() : 0;
          if (!it->overlay->root_key.empty()) {
            result.error.key = it->overlay->root_key + "." + error.key();
          }
          break;
        }
      }
    }
  } catch (const YAML::Exception& error) {
    // yaml-cpp refusing an operation of the merge (a key that is itself a list, ...).
    result.error = ConfigError{source, "", error.mark.line >= 0 ? error.mark.line + 1 : 0,
                               "not valid YAML: " + error.msg};
  }
  return result;
}

ConfigResult load_config_file(const std::string& path, std::span<const ConfigOverlay> overlays) {
  std::ifstream file(path);
  if (!file) {
    ConfigResult result;
    result.error = ConfigError{path, "", 0, "cannot open the file"};
    return result;
  }
  std::ostringstream contents;
  contents << file.rdbuf();
  return parse_config(contents.str(), path, overlays);
}

}  // namespace firmware
