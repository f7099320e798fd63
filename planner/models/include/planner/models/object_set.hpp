// The built-in objects, by name: primitives and a set resembling the paper's
// (flask on a narrow stand, mug, book, bottle, model airplane, glass), each
// with a default pose and a support obstacle.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "planner/models/object_model.hpp"

namespace planner::models {

struct BuiltinObjectInfo {
  std::string name;
  std::string description;  // one line, for --help
};

std::vector<BuiltinObjectInfo> builtin_objects();

// Throws std::invalid_argument listing the known names for an unknown one.
ObjectModel make_builtin_object(std::string_view name);

// A built-in name, or else a mesh file path (then scale applies).
ObjectModel load_object_by_name_or_path(const std::string& name_or_path, double scale = 1.0);

// World height of the table top every built-in object stands on.
inline constexpr double kTableTopHeight_m = 0.75;

}  // namespace planner::models
