// The checked reader of checked_yaml.hpp.
#include "planner/yaml/checked_yaml.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <numbers>
#include <sstream>
#include <utility>

namespace planner::yaml {
namespace {

int line_of(const YAML::Node& node) {
  const YAML::Mark mark = node.Mark();
  return mark.line >= 0 ? mark.line + 1 : 0;
}

// "a, b, c"
std::string comma_list(std::initializer_list<std::string_view> names) {
  std::string list;
  for (const std::string_view name : names) {
    if (!list.empty()) {
      list += ", ";
    }
    list += name;
  }
  return list;
}

std::string number_text(double value) {
  std::ostringstream text;
  text << value;
  return text.str();
}

std::string range_text(double min, double max) {
  return "[" + number_text(min) + ", " + number_text(max) + "]";
}

// Positions and angles of a pose: generous bounds that still catch a value
// written in millimetres-of-a-kilometre or in degrees.
constexpr double kMaxPosition_m = 1e3;
constexpr double kMaxAngle_rad = 2.0 * std::numbers::pi;

constexpr const char* kPoseSyntax =
    "{xyz: [x, y, z], rpy: [roll, pitch, yaw]} (metres; radians, URDF fixed axes: roll about x, "
    "then pitch about y, then yaw about z; both keys optional, default 0)";

}  // namespace

Value::Value(const YAML::Node& node, bool present, std::string key,
             std::shared_ptr<const std::string> source, int line)
    : node_(node),
      present_(present),
      key_(std::move(key)),
      source_(std::move(source)),
      line_(line) {}

Value Value::document(const YAML::Node& root, std::string source) {
  const int line = root.IsDefined() ? line_of(root) : 0;
  return Value(root, true, "", std::make_shared<const std::string>(std::move(source)), line);
}

Value& Value::operator=(const Value& other) {
  if (this != &other) {
    node_.reset(other.node_);
    present_ = other.present_;
    key_ = other.key_;
    source_ = other.source_;
    line_ = other.line_;
  }
  return *this;
}

Value& Value::operator=(Value&& other) {
  node_.reset(other.node_);
  present_ = other.present_;
  key_ = std::move(other.key_);
  source_ = std::move(other.source_);
  line_ = other.line_;
  return *this;
}

Value Value::child(const YAML::Node& node, std::string key) const {
  const int line = line_of(node);
  return Value(node, true, std::move(key), source_, line > 0 ? line : line_);
}

Value Value::absent_child(std::string key) const {
  return Value(YAML::Node(), false, std::move(key), source_, line_);
}

void Value::fail(const std::string& problem) const {
  throw Error(ErrorInfo{*source_, key_, line_, problem});
}

void Value::require_present() const {
  if (!present_) {
    fail("is required but missing");
  }
}

std::string Value::described() const {
  if (node_.IsScalar()) {
    return "'" + node_.Scalar() + "'";
  }
  if (node_.IsSequence()) {
    return "a list";
  }
  if (node_.IsMap()) {
    return "a mapping";
  }
  return "an empty value";
}

Value Value::operator[](std::string_view name) const {
  std::string key = key_.empty() ? std::string(name) : key_ + "." + std::string(name);
  if (!present_) {
    return absent_child(std::move(key));
  }
  if (!node_.IsMap()) {
    fail("must be a mapping, got " + described());
  }
  const YAML::Node found = node_[std::string(name)];
  if (!found.IsDefined()) {
    return absent_child(std::move(key));
  }
  return child(found, std::move(key));
}

void Value::only_keys(std::initializer_list<std::string_view> known) const {
  require_present();
  if (!node_.IsMap()) {
    fail("must be a mapping, got " + described());
  }
  for (const auto& entry : node_) {
    const Value name = child(entry.first, key_);
    if (!entry.first.IsScalar()) {
      name.fail("a key must be a plain name, got " + name.described());
    }
    const std::string& text = entry.first.Scalar();
    if (std::find(known.begin(), known.end(), text) == known.end()) {
      // The key's own line; a key merged into another document (handctl's
      // overlays) has none, its value still has the line it was written on.
      const int key_line = line_of(entry.first);
      const Value unknown =
          child(key_line > 0 ? entry.first : entry.second, key_.empty() ? text : key_ + "." + text);
      unknown.fail("unknown key (known: " + comma_list(known) + ")");
    }
  }
}

std::vector<Value> Value::items(std::size_t min_count, std::size_t max_count,
                                std::string_view what) const {
  require_present();
  const bool fits = node_.IsSequence() && node_.size() >= min_count && node_.size() <= max_count;
  if (!fits) {
    constexpr std::size_t kAny = std::numeric_limits<std::size_t>::max();
    std::string shape;
    if (min_count == max_count) {
      shape = "a list of " + std::to_string(min_count);
    } else if (max_count == kAny) {
      shape = min_count == 0   ? std::string("a list of")
              : min_count == 1 ? std::string("a non-empty list of")
                               : "a list of at least " + std::to_string(min_count);
    } else if (min_count == 0) {
      shape = "a list of at most " + std::to_string(max_count);
    } else {
      shape = "a list of " + std::to_string(min_count) + " to " + std::to_string(max_count);
    }
    const std::string got =
        node_.IsSequence() ? std::to_string(node_.size()) + " items" : described();
    fail("must be " + shape + " " + std::string(what) + ", got " + got);
  }
  std::vector<Value> result;
  result.reserve(node_.size());
  for (std::size_t index = 0; index < node_.size(); ++index) {
    result.push_back(child(node_[index], key_ + "[" + std::to_string(index) + "]"));
  }
  return result;
}

double Value::number(double min, double max) const {
  require_present();
  double value = 0.0;
  if (!node_.IsScalar() || !YAML::convert<double>::decode(node_, value)) {
    fail("must be a number, got " + described());
  }
  if (!std::isfinite(value)) {
    fail("must be a finite number, got " + described());
  }
  if (value < min || value > max) {
    fail("must be in " + range_text(min, max) + ", got " + number_text(value));
  }
  return value;
}

double Value::number_or(double fallback, double min, double max) const {
  return present_ ? number(min, max) : fallback;
}

std::int64_t Value::integer(std::int64_t min, std::int64_t max) const {
  require_present();
  std::int64_t value = 0;
  if (!node_.IsScalar() || !YAML::convert<std::int64_t>::decode(node_, value)) {
    fail("must be an integer, got " + described());
  }
  if (value < min || value > max) {
    fail("must be in [" + std::to_string(min) + ", " + std::to_string(max) + "], got " +
         std::to_string(value));
  }
  return value;
}

std::int64_t Value::integer_or(std::int64_t fallback, std::int64_t min, std::int64_t max) const {
  return present_ ? integer(min, max) : fallback;
}

bool Value::boolean() const {
  require_present();
  bool value = false;
  if (!node_.IsScalar() || !YAML::convert<bool>::decode(node_, value)) {
    fail("must be true or false, got " + described());
  }
  return value;
}

bool Value::boolean_or(bool fallback) const {
  return present_ ? boolean() : fallback;
}

std::string Value::text() const {
  require_present();
  if (!node_.IsScalar() || node_.Scalar().empty()) {
    fail("must be a non-empty string, got " + described());
  }
  return node_.Scalar();
}

std::string Value::text_or(std::string fallback) const {
  return present_ ? text() : std::move(fallback);
}

std::string Value::one_of(std::initializer_list<std::string_view> choices) const {
  std::string value = text();
  if (std::find(choices.begin(), choices.end(), value) == choices.end()) {
    fail("must be one of " + comma_list(choices) + ", got '" + value + "'");
  }
  return value;
}

std::string Value::one_of_or(std::string fallback,
                             std::initializer_list<std::string_view> choices) const {
  return present_ ? one_of(choices) : std::move(fallback);
}

std::vector<double> Value::numbers(std::size_t count, double min, double max) const {
  std::vector<double> values;
  for (const Value& item : items(count, count, "numbers")) {
    values.push_back(item.number(min, max));
  }
  return values;
}

std::vector<double> Value::number_list(double min, double max) const {
  std::vector<double> values;
  for (const Value& item : items(0, std::numeric_limits<std::size_t>::max(), "numbers")) {
    values.push_back(item.number(min, max));
  }
  return values;
}

Vector3 Value::vector3(double min, double max) const {
  const std::vector<double> values = numbers(3, min, max);
  return Vector3(values[0], values[1], values[2]);
}

Vector3 Value::direction() const {
  const Vector3 value =
      vector3(-std::numeric_limits<double>::max(), std::numeric_limits<double>::max());
  if (value.norm() < 1e-9) {
    fail("must be a direction, got the zero vector");
  }
  // [1e308, 1e308, 0] or [1e200, 0, 0] has no finite length as computed
  // (the squares overflow): normalised, it is NaN or zero. Found while
  // writing scenario_fuzz's properties: accepted as an approach direction.
  if (!std::isfinite(value.norm())) {
    fail("must be a direction of finite length");
  }
  return value;
}

Pose Value::pose() const {
  require_present();
  if (node_.IsSequence()) {
    fail(std::string("a pose is now ") + kPoseSyntax + "; the list of " +
         std::to_string(node_.size()) +
         " numbers (the old row-major 4x4 matrix form) is no longer read");
  }
  if (!node_.IsMap()) {
    fail(std::string("must be a pose ") + kPoseSyntax + ", got " + described());
  }
  only_keys({"xyz", "rpy"});
  Pose X = Pose::Identity();
  if (const Value xyz = (*this)["xyz"]) {
    X.translation() = xyz.vector3(-kMaxPosition_m, kMaxPosition_m);
  }
  if (const Value rpy = (*this)["rpy"]) {
    X.linear() = rotation_from_rpy(rpy.vector3(-kMaxAngle_rad, kMaxAngle_rad));
  }
  return X;
}

Pose Value::pose_or_identity() const {
  return present_ ? pose() : Pose::Identity();
}

Value parse(std::string_view text, std::string source) {
  YAML::Node root;
  try {
    root = YAML::Load(std::string(text));
  } catch (const YAML::Exception& error) {
    throw Error(ErrorInfo{std::move(source), "", error.mark.line >= 0 ? error.mark.line + 1 : 0,
                          "not valid YAML: " + error.msg});
  }
  return Value::document(root, std::move(source));
}

std::string read_text_file(const std::string& path) {
  std::ifstream file(path, std::ios::binary);
  if (!file) {
    throw Error(ErrorInfo{path, "", 0, "cannot open the file"});
  }
  std::ostringstream contents;
  contents << file.rdbuf();
  return contents.str();
}

Value load_file(const std::string& path) {
  return parse(read_text_file(path), path);
}

Matrix3 rotation_from_rpy(const Vector3& rpy_rad) {
  return (Eigen::AngleAxisd(rpy_rad.z(), Vector3::UnitZ()) *
          Eigen::AngleAxisd(rpy_rad.y(), Vector3::UnitY()) *
          Eigen::AngleAxisd(rpy_rad.x(), Vector3::UnitX()))
      .toRotationMatrix();
}

Vector3 rpy_from_rotation(const Matrix3& R) {
  // R(2, 0) = -sin(pitch), |cos(pitch)| = the length of the first column's x-y part;
  // atan2 of both keeps pitch accurate near +-90 deg, where asin is not.
  const double cos_pitch = std::hypot(R(0, 0), R(1, 0));
  const double pitch = std::atan2(-R(2, 0), cos_pitch);
  if (cos_pitch < 1e-10) {
    // Gimbal lock: only yaw - roll (or yaw + roll) is defined; take roll 0.
    return Vector3(0.0, pitch, std::atan2(-R(0, 1), R(1, 1)));
  }
  return Vector3(std::atan2(R(2, 1), R(2, 2)), pitch, std::atan2(R(1, 0), R(0, 0)));
}

}  // namespace planner::yaml
