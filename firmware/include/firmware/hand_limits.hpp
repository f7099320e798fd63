// Compile-time capacities of the controller, shared by its fixed-size arrays.
#pragma once

#include <cstddef>

#include "planner/online/solution_snapshot.hpp"

namespace firmware {

// The actuator side holds as many DOFs as a planner solution can describe.
inline constexpr std::size_t kMaxHandDofs = planner::online::kMaxSolutionDofs;

}  // namespace firmware
