// Picks the planner solution to pre-shape for: the one nearest the current
// wrist pose by GraspIt!'s on-line distance (distanceOutsideApproach,
// graspit-planner.md §1), quality (epsilon) as tie-break, with hysteresis so
// the choice does not flicker. Solutions beyond max_distance are dropped.
#pragma once

#include <cstddef>
#include <cstdint>
#include <numbers>
#include <optional>

#include "planner/core/pose.hpp"
#include "planner/online/solution_snapshot.hpp"

namespace firmware {

struct SelectionParams {
  double angle_scale_rad = std::numbers::pi / 4.0;  // an angle of pi/4 counts as distance 1
  double lateral_scale_m = 0.050;                   // 50 mm sideways counts as distance 1
  double max_distance = 1.0;    // farther solutions are dropped (the reference's cut-off)
  double hysteresis = 0.1;      // a new choice must be nearer by this much
  double tie_tolerance = 0.02;  // distances closer than this are ties: higher epsilon wins
};

// The reference's measure: the solution's hand pose relative to the current
// hand pose, ignoring motion along the approach axis (+z of the hand frame).
struct ApproachDistance {
  double value = 0.0;  // max(|angle| / angle_scale, lateral / lateral_scale), >= 0
  bool ahead = true;   // the solution lies ahead of the wrist along the approach
  double angle_rad = 0.0;
  double lateral_m = 0.0;
  double translation_m = 0.0;  // full wrist-to-solution distance (drives the opening)
};

// \note real-time safe
ApproachDistance approach_distance(const planner::Pose& X_ObjectHandNow,
                                   const planner::Pose& X_ObjectHandSolution,
                                   const SelectionParams& params) noexcept;

// A usable solution: DOF count matching the hand, finite postures and pose.
// \note real-time safe
bool solution_is_usable(const planner::online::GraspSolution& solution,
                        std::size_t hand_dof_count) noexcept;

struct Selection {
  std::size_t index = 0;  // into SolutionSnapshot::solutions
  std::uint64_t solution_id = 0;
  ApproachDistance distance;
};

class SolutionSelector {
 public:
  SolutionSelector(const SelectionParams& params, std::size_t hand_dof_count) noexcept
      : params_(params), hand_dof_count_(hand_dof_count) {}

  // The solution to follow now, or nothing (no usable solution near enough).
  // \note real-time safe
  std::optional<Selection> select(const planner::online::SolutionSnapshot& snapshot,
                                  const planner::Pose& X_ObjectHandNow) noexcept;

  void forget() noexcept { current_id_.reset(); }

 private:
  SelectionParams params_;
  std::size_t hand_dof_count_;
  std::optional<std::uint64_t> current_id_;
};

}  // namespace firmware
