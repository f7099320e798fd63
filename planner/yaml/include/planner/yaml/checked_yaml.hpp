// The one checked YAML reader: a Value is a node of a parsed document that
// knows its file, its line and its dotted key ("hand.dofs[1].max_rad"), so
// every getter that refuses a value throws an Error (yaml_error.hpp) naming
// all three: "handctl.yaml:12: key 'rt.rate_hz': must be in [10, 10000], got 0".
//
// Getters check type and range and reject NaN and infinities. A getter
// called on an absent key fails with "is required but missing" (at the line
// of the mapping that lacks it); the *_or forms return their fallback
// instead. Configuration time only (exceptions, allocation).
//
// The one pose syntax: {xyz: [x, y, z], rpy: [roll, pitch, yaw]}, metres and
// radians, both keys optional (default 0), rpy as in URDF: fixed axes, roll
// about x, then pitch about y, then yaw about z, R = Rz(yaw) Ry(pitch) Rx(roll).
#pragma once

#include <yaml-cpp/yaml.h>

#include <cstddef>
#include <cstdint>
#include <initializer_list>
#include <limits>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "planner/core/pose.hpp"
#include "planner/yaml/yaml_error.hpp"

namespace planner::yaml {

class Value {
 public:
  // The root of an already parsed (or merged) tree; errors name `source`.
  static Value document(const YAML::Node& root, std::string source);

  // Assignment rebinds (YAML::Node's own operator= would overwrite the node
  // it refers to, inside the document).
  Value(const Value&) = default;
  Value(Value&&) = default;
  Value& operator=(const Value& other);
  Value& operator=(Value&& other);
  ~Value() = default;

  bool present() const noexcept { return present_; }
  explicit operator bool() const noexcept { return present_; }
  const std::string& key() const noexcept { return key_; }
  const std::string& source() const noexcept { return *source_; }
  // The node's line, or for an absent key the line of the mapping that lacks it; 0 = unknown.
  int line() const noexcept { return line_; }
  // The yaml-cpp node, for what the getters do not cover (merging trees).
  const YAML::Node& node() const noexcept { return node_; }

  // Throws the Error for this value's file, line and key.
  [[noreturn]] void fail(const std::string& problem) const;

  // A key of this mapping; absent when not there (or when this is absent).
  // Fails when this value is present but not a mapping.
  Value operator[](std::string_view name) const;
  // This must be a mapping whose keys are all in `known`; an unknown key
  // fails at its own line, listing the known ones.
  void only_keys(std::initializer_list<std::string_view> known) const;
  // This must be a list of min_count to max_count items ("must be a list of
  // 1 to 20 DOF descriptions"); items are keyed "key[i]".
  std::vector<Value> items(std::size_t min_count = 0,
                           std::size_t max_count = std::numeric_limits<std::size_t>::max(),
                           std::string_view what = "entries") const;

  // A finite number in [min, max].
  double number(double min, double max) const;
  double number_or(double fallback, double min, double max) const;
  // An integer (no fraction, no exponent) in [min, max].
  std::int64_t integer(std::int64_t min, std::int64_t max) const;
  std::int64_t integer_or(std::int64_t fallback, std::int64_t min, std::int64_t max) const;
  bool boolean() const;
  bool boolean_or(bool fallback) const;
  // A non-empty string.
  std::string text() const;
  std::string text_or(std::string fallback) const;
  // One of `choices`, spelt exactly.
  std::string one_of(std::initializer_list<std::string_view> choices) const;
  std::string one_of_or(std::string fallback,
                        std::initializer_list<std::string_view> choices) const;
  // A list of exactly `count` finite numbers, each in [min, max].
  std::vector<double> numbers(std::size_t count, double min, double max) const;
  // A list of any length of finite numbers, each in [min, max].
  std::vector<double> number_list(double min, double max) const;
  // [x, y, z], each in [min, max].
  Vector3 vector3(double min, double max) const;
  // [x, y, z], finite, not all zero; returned as written (not normalised).
  Vector3 direction() const;
  // The pose syntax of the file head; the old 16-number matrix list is refused
  // with a message that gives the syntax.
  Pose pose() const;
  Pose pose_or_identity() const;

 private:
  Value(const YAML::Node& node, bool present, std::string key,
        std::shared_ptr<const std::string> source, int line);
  Value child(const YAML::Node& node, std::string key) const;
  Value absent_child(std::string key) const;
  void require_present() const;
  std::string described() const;  // "'fast'", "a list", ... for "got ..."

  YAML::Node node_;
  bool present_ = false;
  std::string key_;
  std::shared_ptr<const std::string> source_;
  int line_ = 0;
};

// Parses `text`; invalid YAML throws an Error with the line ("not valid YAML: ...").
Value parse(std::string_view text, std::string source);
// Reads and parses a file; a file that cannot be opened is "cannot open the file".
Value load_file(const std::string& path);
// Only the reading, for callers that keep the text (overlays parse it again).
std::string read_text_file(const std::string& path);

// The rotation of an rpy triple (see the file head).
Matrix3 rotation_from_rpy(const Vector3& rpy_rad);
// Its inverse, for writing a pose in the file syntax: roll and yaw in
// [-pi, pi], pitch in [-pi/2, pi/2].
Vector3 rpy_from_rotation(const Matrix3& rotation);

}  // namespace planner::yaml
