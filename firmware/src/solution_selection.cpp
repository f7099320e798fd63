// Solution choice for the pre-shape.
#include "firmware/solution_selection.hpp"

#include <algorithm>
#include <cmath>

namespace firmware {

ApproachDistance approach_distance(const planner::Pose& X_ObjectHandNow,
                                   const planner::Pose& X_ObjectHandSolution,
                                   const SelectionParams& params) noexcept {
  return planner::online::distance_outside_approach(
      X_ObjectHandNow, X_ObjectHandSolution, planner::Vector3::UnitZ(),
      {params.angle_scale_rad, params.lateral_scale_m});
}

bool solution_is_usable(const planner::online::GraspSolution& solution, std::size_t hand_dof_count,
                        const SelectionParams& params) noexcept {
  constexpr double kRangeTolerance_rad = 1e-6;
  constexpr double kRotationTolerance = 1e-6;
  if (solution.dof_count != hand_dof_count || hand_dof_count > planner::online::kMaxSolutionDofs ||
      hand_dof_count > kMaxHandDofs) {
    return false;
  }
  for (std::size_t dof = 0; dof < hand_dof_count; ++dof) {
    for (const double value : {solution.pregrasp_dofs_rad[dof], solution.closed_dofs_rad[dof]}) {
      // NaN fails both comparisons' negation: it is not inside any range.
      if (!(value >= params.min_rad[dof] - kRangeTolerance_rad &&
            value <= params.max_rad[dof] + kRangeTolerance_rad)) {
        return false;
      }
    }
  }
  if (!std::all_of(solution.X_ObjectHand.begin(), solution.X_ObjectHand.end(),
                   [](double value) { return std::isfinite(value); })) {
    return false;
  }
  const planner::Pose pose = planner::from_row_major(solution.X_ObjectHand);
  const planner::Matrix3 rotation = pose.linear();
  return (rotation.transpose() * rotation - planner::Matrix3::Identity()).cwiseAbs().maxCoeff() <=
             kRotationTolerance &&
         rotation.determinant() > 0.0;
}

std::optional<Selection> SolutionSelector::select(
    const planner::online::SolutionSnapshot& snapshot, const planner::Pose& X_ObjectHandNow,
    double position_sigma_m, double angle_sigma_rad,
    const planner::online::PostureWish* wish) noexcept {
  const bool wished = wish != nullptr && wish->any();
  const std::size_t count =
      std::min<std::size_t>(snapshot.solution_count, planner::online::kMaxSolutions);
  std::optional<Selection> best;
  std::optional<Selection> current;
  const bool new_snapshot = counted_sequence_ != snapshot.sequence;
  counted_sequence_ = snapshot.sequence;
  for (std::size_t index = 0; index < count; ++index) {
    const planner::online::GraspSolution& solution = snapshot.solutions[index];
    if (!solution_is_usable(solution, hand_dof_count_, params_)) {
      rejected_solutions_ += new_snapshot ? 1 : 0;
      continue;
    }
    const ApproachDistance distance =
        approach_distance(X_ObjectHandNow, planner::from_row_major(solution.X_ObjectHand), params_);
    if (distance.value > params_.max_distance) {
      continue;  // the user moved away from it: dropped
    }
    Selection candidate{index, solution.solution_id, distance};
    if (wished) {
      candidate.wish_distance = planner::online::wish_distance(
          *wish, {solution.pregrasp_amplitudes.data(),
                  std::min<std::size_t>(solution.amplitude_count,
                                        planner::online::kMaxSolutionAmplitudes)});
      candidate.weighted_wish_distance = params_.wish_weight * candidate.wish_distance;
    }
    if (current_id_ && *current_id_ == solution.solution_id) {
      current = candidate;
    }
    if (!best) {
      best = candidate;
      continue;
    }
    const double difference = candidate.score() - best->score();
    const bool nearer = difference < -params_.tie_tolerance;
    const bool tie_but_better = std::abs(difference) <= params_.tie_tolerance &&
                                solution.epsilon > snapshot.solutions[best->index].epsilon;
    if (nearer || tie_but_better) {
      best = candidate;
    }
  }
  // Keep the present choice unless the best one is clearly nearer.
  const double wish_noise = wished ? params_.wish_weight * wish->noise : 0.0;
  const double hysteresis =
      params_.hysteresis + 3.0 * (position_sigma_m / params_.lateral_scale_m +
                                  angle_sigma_rad / params_.angle_scale_rad + wish_noise);
  if (current && best && best->score() > current->score() - hysteresis) {
    best = current;
  }
  current_id_ = best ? std::optional<std::uint64_t>(best->solution_id) : std::nullopt;
  return best;
}

}  // namespace firmware
