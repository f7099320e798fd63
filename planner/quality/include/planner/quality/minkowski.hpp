// Enumerates the L-infinity GWS points for the Qhull reference: every sum of
// one choice per contact from {0, its wrenches}, (m+1)^n points in all.
#pragma once

#include <cstddef>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "planner/quality/contact.hpp"

namespace planner::quality {

// Refuse sums larger than this: a 6-D hull of more points is not a sane
// reference computation (GraspIt! refused past INT_MAX/6; we are stricter).
inline constexpr std::size_t kMaxMinkowskiPoints = 200000;

// Number of points of the sum, or nullopt past max_points (or on overflow).
std::optional<std::size_t> minkowski_point_count(std::span<const std::size_t> wrench_counts,
                                                 std::size_t max_points = kMaxMinkowskiPoints);

// Fills `out` with the sum's points; on refusal returns an error message
// naming the size, leaving `out` empty.
std::optional<std::string> minkowski_points(std::span<const Wrench> wrenches,
                                            std::span<const std::size_t> wrench_counts,
                                            std::vector<Wrench>& out,
                                            std::size_t max_points = kMaxMinkowskiPoints);

}  // namespace planner::quality
