// L-infinity GWS point enumeration (see the header).
#include "planner/quality/minkowski.hpp"

namespace planner::quality {

std::optional<std::size_t> minkowski_point_count(std::span<const std::size_t> wrench_counts,
                                                 std::size_t max_points) {
  std::size_t total = 1;
  for (const std::size_t count : wrench_counts) {
    const std::size_t choices = count + 1;
    if (total > max_points / choices) {
      return std::nullopt;
    }
    total *= choices;
  }
  return total;
}

std::optional<std::string> minkowski_points(std::span<const Wrench> wrenches,
                                            std::span<const std::size_t> wrench_counts,
                                            std::vector<Wrench>& out, std::size_t max_points) {
  out.clear();
  const std::optional<std::size_t> total = minkowski_point_count(wrench_counts, max_points);
  if (!total) {
    return "L-infinity GWS: the Minkowski sum of " + std::to_string(wrench_counts.size()) +
           " contacts has more than " + std::to_string(max_points) +
           " points; use the L1 GWS or fewer contacts/edges";
  }
  out.reserve(*total);
  out.push_back(Wrench::Zero());
  std::size_t begin = 0;
  for (const std::size_t count : wrench_counts) {
    const std::size_t previous = out.size();
    for (std::size_t k = 0; k < count; ++k) {
      for (std::size_t i = 0; i < previous; ++i) {
        out.push_back(out[i] + wrenches[begin + k]);
      }
    }
    begin += count;
  }
  return std::nullopt;
}

}  // namespace planner::quality
