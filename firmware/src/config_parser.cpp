// YAML -> ControllerConfig with key-naming errors. Exceptions are used inside
// (configuration time, never the RT path) and turned into a ConfigError.
#include "firmware/config_parser.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <initializer_list>
#include <limits>
#include <set>
#include <sstream>
#include <utility>
#include <vector>

#include "firmware/key_names.hpp"

namespace firmware {

std::string ConfigError::message() const {
  std::ostringstream text;
  text << source;
  if (line > 0) {
    text << ':' << line;
  }
  text << ": ";
  if (!key.empty()) {
    text << "key '" << key << "': ";
  }
  text << problem;
  return text.str();
}

namespace {

struct Failure {
  std::string key;
  int line;
  std::string problem;
};

int line_of(const YAML::Node& node) {
  const YAML::Mark mark = node.Mark();
  return mark.line >= 0 ? mark.line + 1 : 0;
}

[[noreturn]] void fail(const std::string& key, const YAML::Node& node, std::string problem) {
  throw Failure{key, line_of(node), std::move(problem)};
}

std::string join(const std::string& prefix, const std::string& name) {
  return prefix.empty() ? name : prefix + "." + name;
}

std::string scalar_text(const YAML::Node& node) {
  return node.IsScalar() ? "'" + node.Scalar() + "'" : std::string("a non-scalar value");
}

// A mapping node with only the allowed keys.
void expect_map(const YAML::Node& node, const std::string& key,
                std::initializer_list<const char*> allowed) {
  if (!node.IsMap()) {
    fail(key, node, "must be a mapping");
  }
  const std::set<std::string> names(allowed.begin(), allowed.end());
  for (const auto& entry : node) {
    const std::string name = entry.first.as<std::string>();
    if (names.count(name) == 0) {
      std::string list;
      for (const char* allowed_name : allowed) {
        list += list.empty() ? "" : ", ";
        list += allowed_name;
      }
      fail(join(key, name), entry.first, "unknown key (allowed here: " + list + ")");
    }
  }
}

YAML::Node required(const YAML::Node& parent, const std::string& prefix, const char* name) {
  const YAML::Node child = parent[name];
  if (!child) {
    fail(join(prefix, name), parent, "is required but missing");
  }
  return child;
}

double number(const YAML::Node& node, const std::string& key, double min, double max) {
  double value = 0.0;
  if (!node.IsScalar() || !YAML::convert<double>::decode(node, value) || !std::isfinite(value)) {
    fail(key, node, "must be a number, got " + scalar_text(node));
  }
  if (value < min || value > max) {
    std::ostringstream range;
    range << "must be in [" << min << ", " << max << "], got " << value;
    fail(key, node, range.str());
  }
  return value;
}

double number_or(const YAML::Node& parent, const std::string& prefix, const char* name,
                 double fallback, double min, double max) {
  const YAML::Node child = parent[name];
  return child ? number(child, join(prefix, name), min, max) : fallback;
}

long integer(const YAML::Node& node, const std::string& key, long min, long max) {
  long value = 0;
  if (!node.IsScalar() || !YAML::convert<long>::decode(node, value)) {
    fail(key, node, "must be an integer, got " + scalar_text(node));
  }
  if (value < min || value > max) {
    fail(key, node,
         "must be in [" + std::to_string(min) + ", " + std::to_string(max) + "], got " +
             std::to_string(value));
  }
  return value;
}

std::string text(const YAML::Node& node, const std::string& key) {
  if (!node.IsScalar() || node.Scalar().empty()) {
    fail(key, node, "must be a non-empty string");
  }
  return node.Scalar();
}

std::string text_or(const YAML::Node& parent, const std::string& prefix, const char* name,
                    std::string fallback) {
  const YAML::Node child = parent[name];
  return child ? text(child, join(prefix, name)) : fallback;
}

bool boolean(const YAML::Node& node, const std::string& key) {
  bool value = false;
  if (!node.IsScalar() || !YAML::convert<bool>::decode(node, value)) {
    fail(key, node, "must be true or false, got " + scalar_text(node));
  }
  return value;
}

std::string one_of(const YAML::Node& node, const std::string& key,
                   std::initializer_list<const char*> choices) {
  const std::string value = text(node, key);
  std::string list;
  for (const char* choice : choices) {
    if (value == choice) {
      return value;
    }
    list += list.empty() ? "" : ", ";
    list += choice;
  }
  fail(key, node, "must be one of " + list + ", got '" + value + "'");
}

// 16 numbers, row-major 4x4, bottom row 0 0 0 1, proper rotation.
planner::Pose pose(const YAML::Node& node, const std::string& key) {
  if (!node.IsSequence() || node.size() != 16) {
    fail(key, node, "must be a list of 16 numbers (row-major 4x4 pose)");
  }
  std::array<double, 16> values{};
  for (std::size_t index = 0; index < 16; ++index) {
    values[index] = number(node[index], key + "[" + std::to_string(index) + "]",
                           -std::numeric_limits<double>::max(), std::numeric_limits<double>::max());
  }
  if (values[12] != 0 || values[13] != 0 || values[14] != 0 || values[15] != 1) {
    fail(key, node, "bottom row must be 0 0 0 1");
  }
  const planner::Pose result = planner::from_row_major(values);
  const planner::Matrix3 rotation = result.rotation();
  const double orthogonality_error =
      (rotation * rotation.transpose() - planner::Matrix3::Identity()).norm();
  if (orthogonality_error > 1e-6 || rotation.determinant() < 0) {
    fail(key, node, "rotation part must be orthonormal with determinant +1");
  }
  return result;
}

planner::Pose pose_or_identity(const YAML::Node& parent, const std::string& prefix,
                               const char* name) {
  const YAML::Node child = parent[name];
  return child ? pose(child, join(prefix, name)) : planner::Pose::Identity();
}

DofConfig parse_dof(const YAML::Node& node, const std::string& key) {
  expect_map(node, key,
             {"name", "min_rad", "max_rad", "open_rad", "opens_with_distance", "max_velocity_rad_s",
              "max_acceleration_rad_s2", "max_step_rad"});
  constexpr double kAngleBound = 2.0 * 3.14159265358979323846;
  DofConfig dof;
  dof.name = text(required(node, key, "name"), join(key, "name"));
  dof.limits.min_rad =
      number(required(node, key, "min_rad"), join(key, "min_rad"), -kAngleBound, kAngleBound);
  const YAML::Node max_node = required(node, key, "max_rad");
  dof.limits.max_rad = number(max_node, join(key, "max_rad"), -kAngleBound, kAngleBound);
  if (dof.limits.max_rad <= dof.limits.min_rad) {
    fail(join(key, "max_rad"), max_node, "must be greater than min_rad");
  }
  const YAML::Node open_node = required(node, key, "open_rad");
  dof.open_rad = number(open_node, join(key, "open_rad"), dof.limits.min_rad, dof.limits.max_rad);
  const YAML::Node opens = node["opens_with_distance"];
  dof.opens_with_distance = opens ? boolean(opens, join(key, "opens_with_distance")) : true;
  dof.limits.max_velocity_rad_s = number(required(node, key, "max_velocity_rad_s"),
                                         join(key, "max_velocity_rad_s"), 1e-3, 100.0);
  dof.limits.max_acceleration_rad_s2 = number(required(node, key, "max_acceleration_rad_s2"),
                                              join(key, "max_acceleration_rad_s2"), 1e-3, 1e4);
  dof.limits.max_step_rad =
      number(required(node, key, "max_step_rad"), join(key, "max_step_rad"), 1e-6, 1.0);
  return dof;
}

void parse_hand(const YAML::Node& node, ControllerConfig& config) {
  const std::string key = "hand";
  expect_map(
      node, key,
      {"model", "models_dir", "close_torque_nm", "max_close_torque_nm", "X_WristHand", "dofs"});
  config.hand_model = text(required(node, key, "model"), "hand.model");
  config.models_dir = text_or(node, key, "models_dir", config.models_dir);
  config.mounting.X_WristHand = pose_or_identity(node, key, "X_WristHand");
  const YAML::Node dofs = required(node, key, "dofs");
  if (!dofs.IsSequence() || dofs.size() == 0 || dofs.size() > kMaxHandDofs) {
    fail("hand.dofs", dofs,
         "must be a list of 1 to " + std::to_string(kMaxHandDofs) + " DOF descriptions");
  }
  for (std::size_t index = 0; index < dofs.size(); ++index) {
    config.dofs.push_back(parse_dof(dofs[index], "hand.dofs[" + std::to_string(index) + "]"));
  }
  config.max_close_torque_nm =
      number(required(node, key, "max_close_torque_nm"), "hand.max_close_torque_nm", 0.0, 100.0);
  const YAML::Node torque = required(node, key, "close_torque_nm");
  config.close_torque_nm = number(torque, "hand.close_torque_nm", 0.0, 100.0);
  if (config.close_torque_nm > config.max_close_torque_nm) {
    fail("hand.close_torque_nm", torque, "must not exceed hand.max_close_torque_nm");
  }
}

void parse_tracker(const YAML::Node& node, ControllerConfig& config) {
  const std::string key = "tracker";
  expect_map(node, key, {"port", "baud", "format", "range_in", "X_SensorWrist"});
  config.tracker.port = text(required(node, key, "port"), "tracker.port");
  const YAML::Node baud = node["baud"];
  if (baud) {
    const long value = integer(baud, "tracker.baud", 2400, 115200);
    if (value != 2400 && value != 4800 && value != 9600 && value != 19200 && value != 38400 &&
        value != 57600 && value != 115200) {
      fail("tracker.baud", baud, "must be a Flock of Birds rate (2400 ... 115200)");
    }
    config.tracker.baud = static_cast<std::uint32_t>(value);
  }
  const YAML::Node format = node["format"];
  if (format) {
    config.tracker.format =
        one_of(format, "tracker.format", {"position-angles", "position-matrix"});
  }
  const YAML::Node range = node["range_in"];
  if (range) {
    config.tracker.range_in = number(range, "tracker.range_in", 36, 144);
    if (config.tracker.range_in != 36 && config.tracker.range_in != 72 &&
        config.tracker.range_in != 144) {
      fail("tracker.range_in", range, "must be 36, 72 or 144 (inches)");
    }
  }
  config.mounting.X_SensorWrist = pose_or_identity(node, key, "X_SensorWrist");
}

void parse_threads(const YAML::Node& node, ControllerConfig& config) {
  if (!node.IsMap()) {
    fail("threads", node, "must be a mapping of thread names");
  }
  for (const auto& entry : node) {
    const std::string name = entry.first.as<std::string>();
    const std::string key = "threads." + name;
    const auto role = thread_role_from_key(name);
    if (!role) {
      fail(key, entry.first,
           "unknown thread (allowed: rt_loop, planner_stage1, planner_stage2_tester, logger)");
    }
    const YAML::Node spec_node = entry.second;
    expect_map(spec_node, key, {"policy", "priority", "cpu", "stack_kib"});
    ThreadSpec& spec = config.threads[static_cast<std::size_t>(*role)];
    if (spec_node["policy"]) {
      spec.policy = one_of(spec_node["policy"], key + ".policy", {"fifo", "other"}) == "fifo"
                        ? SchedulingPolicy::fifo
                        : SchedulingPolicy::other;
    }
    if (spec_node["priority"]) {
      spec.priority = static_cast<int>(integer(spec_node["priority"], key + ".priority", 0, 99));
    }
    if (spec_node["cpu"]) {
      spec.cpu = static_cast<int>(integer(spec_node["cpu"], key + ".cpu", -1, 1023));
    }
    if (spec_node["stack_kib"]) {
      spec.stack_bytes =
          static_cast<std::size_t>(integer(spec_node["stack_kib"], key + ".stack_kib", 64, 65536)) *
          1024;
    }
    if (spec.policy == SchedulingPolicy::fifo && (spec.priority < 1 || spec.priority > 99)) {
      fail(key + ".priority", spec_node, "must be in [1, 99] for policy fifo");
    }
  }
}

ControllerConfig parse_document(const YAML::Node& root) {
  expect_map(root, "",
             {"hand", "can", "tracker", "input", "object", "X_WorldTracker", "rt", "watchdogs",
              "recovery", "interaction", "threads", "planner"});
  ControllerConfig config;
  parse_hand(required(root, "", "hand"), config);

  const YAML::Node can = required(root, "", "can");
  expect_map(can, "can", {"interface"});
  config.can_interface = text(required(can, "can", "interface"), "can.interface");

  parse_tracker(required(root, "", "tracker"), config);

  const YAML::Node input = required(root, "", "input");
  expect_map(input, "input", {"device", "close_key", "open_key"});
  config.input.device = text(required(input, "input", "device"), "input.device");
  config.input.close_key = text_or(input, "input", "close_key", config.input.close_key);
  config.input.open_key = text_or(input, "input", "open_key", config.input.open_key);
  for (const char* name : {"close_key", "open_key"}) {
    const std::string& value =
        std::string(name) == "close_key" ? config.input.close_key : config.input.open_key;
    if (!key_code_from_name(value)) {
      fail(std::string("input.") + name, input[name] ? input[name] : input,
           "unknown key name '" + value + "' (use a linux input name such as KEY_C or BTN_0)");
    }
  }
  if (config.input.close_key == config.input.open_key) {
    fail("input.open_key", input, "must differ from input.close_key");
  }

  const YAML::Node object = required(root, "", "object");
  expect_map(object, "object", {"mesh", "scale", "X_WorldObject"});
  config.object_mesh = text(required(object, "object", "mesh"), "object.mesh");
  config.planner.object_scale =
      number_or(object, "object", "scale", config.planner.object_scale, 1e-4, 1e4);
  config.mounting.X_WorldObject =
      pose(required(object, "object", "X_WorldObject"), "object.X_WorldObject");
  config.mounting.X_WorldTracker = pose(required(root, "", "X_WorldTracker"), "X_WorldTracker");

  if (const YAML::Node rt = root["rt"]) {
    expect_map(rt, "rt", {"rate_hz"});
    config.rate_hz = number_or(rt, "rt", "rate_hz", config.rate_hz, 10.0, 10000.0);
  }
  if (const YAML::Node watchdogs = root["watchdogs"]) {
    const std::string key = "watchdogs";
    expect_map(watchdogs, key, {"tracker_silent_s", "planner_stall_s", "max_overruns_per_s"});
    WatchdogConfig& w = config.watchdogs;
    w.tracker_silent_s =
        number_or(watchdogs, key, "tracker_silent_s", w.tracker_silent_s, 1e-3, 10.0);
    w.planner_stall_s =
        number_or(watchdogs, key, "planner_stall_s", w.planner_stall_s, 1e-2, 600.0);
    if (const YAML::Node overruns = watchdogs["max_overruns_per_s"]) {
      w.max_overruns_per_s =
          static_cast<std::uint32_t>(integer(overruns, "watchdogs.max_overruns_per_s", 0, 10000));
    }
  }
  if (const YAML::Node recovery = root["recovery"]) {
    expect_map(recovery, "recovery", {"enabled", "open_presses", "within_s"});
    RecoveryConfig& r = config.recovery;
    if (const YAML::Node enabled = recovery["enabled"]) {
      r.enabled = boolean(enabled, "recovery.enabled");
    }
    if (const YAML::Node presses = recovery["open_presses"]) {
      r.open_presses = static_cast<std::uint32_t>(
          integer(presses, "recovery.open_presses", 2, RecoveryConfig::kMaxOpenPresses));
    }
    r.within_s = number_or(recovery, "recovery", "within_s", r.within_s, 0.1, 30.0);
  }
  if (const YAML::Node interaction = root["interaction"]) {
    const std::string key = "interaction";
    expect_map(interaction, key,
               {"open_distance_m", "order_tolerance_rad", "close_settle_s", "close_timeout_s",
                "reopen_distance_m", "angle_scale_rad", "lateral_scale_m", "max_distance",
                "hysteresis", "tie_tolerance"});
    InteractionParams& p = config.interaction;
    p.open_distance_m = number_or(interaction, key, "open_distance_m", p.open_distance_m, 1e-3, 5);
    p.order_tolerance_rad =
        number_or(interaction, key, "order_tolerance_rad", p.order_tolerance_rad, 0.0, 0.5);
    p.close_settle_s = number_or(interaction, key, "close_settle_s", p.close_settle_s, 0.0, 10);
    p.close_timeout_s = number_or(interaction, key, "close_timeout_s", p.close_timeout_s, 0.01, 60);
    p.reopen_distance_m =
        number_or(interaction, key, "reopen_distance_m", p.reopen_distance_m, 0.0, 5);
    SelectionParams& s = p.selection;
    s.angle_scale_rad = number_or(interaction, key, "angle_scale_rad", s.angle_scale_rad, 1e-3, 4);
    s.lateral_scale_m = number_or(interaction, key, "lateral_scale_m", s.lateral_scale_m, 1e-4, 5);
    s.max_distance = number_or(interaction, key, "max_distance", s.max_distance, 0.0, 100);
    s.hysteresis = number_or(interaction, key, "hysteresis", s.hysteresis, 0.0, 10);
    s.tie_tolerance = number_or(interaction, key, "tie_tolerance", s.tie_tolerance, 0.0, 10);
  }
  if (const YAML::Node planner_node = root["planner"]) {
    const std::string key = "planner";
    expect_map(planner_node, key, {"tester_threads", "seed", "slice_s", "tester_idle_search"});
    PlannerSettings& p = config.planner;
    if (const YAML::Node testers = planner_node["tester_threads"]) {
      p.tester_threads =
          static_cast<std::size_t>(integer(testers, "planner.tester_threads", 1, 64));
    }
    if (const YAML::Node seed = planner_node["seed"]) {
      p.seed = static_cast<std::uint64_t>(
          integer(seed, "planner.seed", 0, std::numeric_limits<std::int32_t>::max()));
    }
    p.slice_s = number_or(planner_node, key, "slice_s", p.slice_s, 1e-3, 10.0);
    if (const YAML::Node idle = planner_node["tester_idle_search"]) {
      p.tester_idle_search = boolean(idle, "planner.tester_idle_search");
    }
  }
  if (const YAML::Node threads = root["threads"]) {
    parse_threads(threads, config);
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
  result.error.source = std::string(source_name);
  std::vector<LoadedOverlay> loaded;
  try {
    const YAML::Node root = YAML::Load(std::string(yaml_text));
    if (!root || root.IsNull()) {
      result.error.problem = "the file is empty";
      return result;
    }
    for (const ConfigOverlay& overlay : overlays) {
      result.error.source = overlay.source;
      YAML::Node over = YAML::Load(overlay.yaml_text);
      if (!overlay.root_key.empty()) {
        over = over[overlay.root_key];
      }
      if (!over || over.IsNull()) {
        continue;
      }
      if (!over.IsMap()) {
        fail(overlay.root_key, over, "must be a mapping of handctl configuration keys");
      }
      merge_into(root, over);
      loaded.push_back({over, &overlay});
    }
    result.error.source = std::string(source_name);
    result.config = parse_document(root);
  } catch (const Failure& failure) {
    // The newest overlay that set the key is where the problem is.
    result.error.line = failure.line;
    for (auto it = loaded.rbegin(); it != loaded.rend(); ++it) {
      if (!failure.key.empty() && has_key(it->root, failure.key)) {
        result.error.source = it->overlay->source;
        result.error.line = it->overlay->has_lines ? failure.line : 0;
        break;
      }
    }
    result.error.key = failure.key;
    if (!result.error.key.empty() && result.error.source != source_name) {
      for (const LoadedOverlay& entry : loaded) {
        if (entry.overlay->source == result.error.source && !entry.overlay->root_key.empty()) {
          result.error.key = entry.overlay->root_key + "." + failure.key;
        }
      }
    }
    result.error.problem = failure.problem;
  } catch (const YAML::Exception& error) {
    result.error.line = error.mark.line >= 0 ? error.mark.line + 1 : 0;
    result.error.problem = "not valid YAML: " + error.msg;
  }
  return result;
}

ConfigResult load_config_file(const std::string& path, std::span<const ConfigOverlay> overlays) {
  std::ifstream file(path);
  if (!file) {
    ConfigResult result;
    result.error.source = path;
    result.error.problem = "cannot open the file";
    return result;
  }
  std::ostringstream contents;
  contents << file.rdbuf();
  return parse_config(contents.str(), path, overlays);
}

}  // namespace firmware
