// The two plug-in points of the stage-1 search: is a placed hand legal, and
// what is its energy (lower is better; negative means "potentially force
// closure" for the potential-quality energy). Synthetic implementations make
// the annealer testable without hand models; the real ones live in
// hand_legality.hpp and potential_quality_energy.hpp.
#pragma once

#include <cstdint>
#include <span>

#include "planner/core/pose.hpp"
#include "planner/search/search_state.hpp"

namespace planner::search {

// A hand placed by one search state. placement_id changes with every new
// placement, so a legality check and an energy that share a posed hand model
// can do the forward kinematics once per placement.
struct HandPlacement {
  std::uint64_t placement_id;
  const SearchState& state;
  std::span<const double> amplitudes;  // eigengrasp amplitudes of the posture
  const Pose& X_ObjectHand;            // wrist pose in the object frame
};

class LegalityCheck {
 public:
  virtual ~LegalityCheck() = default;
  // \note real-time safe: implementations must not allocate or block.
  virtual bool is_legal(const HandPlacement& placement) noexcept = 0;
};

class SearchEnergy {
 public:
  virtual ~SearchEnergy() = default;
  // Called only for legal placements, right after is_legal on the same one.
  // \note real-time safe: implementations must not allocate or block.
  virtual double energy(const HandPlacement& placement) noexcept = 0;
};

}  // namespace planner::search
