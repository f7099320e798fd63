// One point of the stage-1 search space and the description of its variables.
//
// Layout of SearchState::values: the b eigengrasp amplitudes first, then the
// approach distance d (m) and the two cone angles w1, w2 (rad); see
// approach_space.hpp for how they place the hand.
#pragma once

#include <array>
#include <cstddef>
#include <string_view>

namespace planner::search {

// Enough for every hand in the reference set (the human hand's glove set has 6).
inline constexpr std::size_t kMaxEigengrasps = 8;
inline constexpr std::size_t kApproachVariableCount = 3;
inline constexpr std::size_t kMaxSearchVariables = kMaxEigengrasps + kApproachVariableCount;

struct SearchVariable {
  std::string_view name;
  double min_value;
  double max_value;
  double default_value;
  double max_jump;  // a neighbour moves at most this far (Ingber jump in [-1, 1] times this)
  bool circular;    // wraps instead of being redrawn when a jump leaves the range

  double range() const { return max_value - min_value; }
};

struct SearchState {
  std::array<double, kMaxSearchVariables> values{};

  friend bool operator==(const SearchState&, const SearchState&) = default;
};

}  // namespace planner::search
