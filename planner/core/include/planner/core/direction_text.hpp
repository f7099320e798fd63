// The command-line spelling of a direction, "x,y,z" (grasp-tool plan and
// handsim run --approach-from): three finite numbers, nothing after them,
// not all zero. One parser so the tools accept and refuse the same text.
#pragma once

#include <optional>

#include "planner/core/pose.hpp"

namespace planner {

// The unit direction, or nullopt for anything else (the caller names the
// option in its error).
std::optional<Vector3> parse_direction_text(const char* text) noexcept;

}  // namespace planner
