// Picks the planner solution to pre-shape for: the one nearest the current
// wrist pose by GraspIt!'s on-line distance (distanceOutsideApproach,
// graspit-planner.md §1), quality (epsilon) as tie-break, with hysteresis so
// the choice does not flicker. Solutions beyond max_distance are dropped.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <optional>

#include "firmware/hand_limits.hpp"
#include "planner/core/pose.hpp"
#include "planner/online/approach_distance.hpp"
#include "planner/online/posture_wish.hpp"
#include "planner/online/solution_snapshot.hpp"

namespace firmware {

namespace detail {
constexpr std::array<double, kMaxHandDofs> filled(double value) noexcept {
  std::array<double, kMaxHandDofs> values{};
  values.fill(value);
  return values;
}
}  // namespace detail

struct SelectionParams {
  // An angle of pi/4 or 50 mm sideways counts as distance 1 (the reference's).
  double angle_scale_rad = planner::online::kApproachAngleScale_rad;
  double lateral_scale_m = planner::online::kApproachLateralScale_m;
  double max_distance = 1.0;    // farther solutions are dropped (the reference's cut-off)
  double hysteresis = 0.1;      // a new choice must be nearer by this much
  double tie_tolerance = 0.02;  // distances closer than this are ties: higher epsilon wins
  // With a posture wish: a solution's distance grows by this times its
  // wish_distance (posture_wish.hpp; posture_channel.selection_weight).
  double wish_weight = 1.0;
  // The joint ranges: a solution with a posture outside them is not the
  // planner's (a corrupted or foreign output) and is not followed.
  std::array<double, kMaxHandDofs> min_rad =
      detail::filled(-std::numeric_limits<double>::infinity());
  std::array<double, kMaxHandDofs> max_rad =
      detail::filled(std::numeric_limits<double>::infinity());
};

// The reference's measure (planner/online's distance_outside_approach, the
// one implementation) with the hand's approach axis +z and the scales above.
using ApproachDistance = planner::online::ApproachDistance;

// \note real-time safe
ApproachDistance approach_distance(const planner::Pose& X_ObjectHandNow,
                                   const planner::Pose& X_ObjectHandSolution,
                                   const SelectionParams& params) noexcept;

// A usable solution: DOF count matching the hand, postures finite and inside
// the joint ranges (1e-6 rad of rounding allowed), a finite pose whose
// rotation is a rotation.
// \note real-time safe
bool solution_is_usable(const planner::online::GraspSolution& solution, std::size_t hand_dof_count,
                        const SelectionParams& params) noexcept;

struct Selection {
  std::size_t index = 0;  // into SolutionSnapshot::solutions
  std::uint64_t solution_id = 0;
  ApproachDistance distance;
  double wish_distance = 0.0;  // of its pre-grasp from the posture wish (0: no wish)
  // What the choice compares: distance.value + wish_weight * wish_distance.
  double score() const noexcept { return distance.value + weighted_wish_distance; }
  double weighted_wish_distance = 0.0;
};

class SolutionSelector {
 public:
  SolutionSelector(const SelectionParams& params, std::size_t hand_dof_count) noexcept
      : params_(params), hand_dof_count_(hand_dof_count) {}

  // The solution to follow now, or nothing (no usable solution near enough).
  // The hysteresis grows by three standard deviations of the wrist estimate
  // (position_sigma_m, angle_sigma_rad per axis, in the distance's units),
  // so a noisy wrist does not flip between two solutions. With a posture
  // wish, solutions far from the wished
  // posture count farther (SelectionParams::wish_weight), and the
  // hysteresis grows by three of the channel's standard deviations (the
  // wish's noise, weighted alike), so a noisy channel does not flip it.
  // \note real-time safe
  std::optional<Selection> select(const planner::online::SolutionSnapshot& snapshot,
                                  const planner::Pose& X_ObjectHandNow,
                                  double position_sigma_m = 0.0, double angle_sigma_rad = 0.0,
                                  const planner::online::PostureWish* wish = nullptr) noexcept;

  void forget() noexcept { current_id_.reset(); }

  // Solutions found unusable, counted once per snapshot sequence.
  std::uint64_t rejected_solutions() const noexcept { return rejected_solutions_; }

 private:
  SelectionParams params_;
  std::size_t hand_dof_count_;
  std::optional<std::uint64_t> current_id_;
  std::optional<std::uint64_t> counted_sequence_;
  std::uint64_t rejected_solutions_ = 0;
};

}  // namespace firmware
