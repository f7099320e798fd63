// Ranked, fixed-capacity solution list (see solution_list.hpp).
#include "planner/online/solution_list.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "planner/online/approach_distance.hpp"

namespace planner::online {

SolutionList::SolutionList(std::size_t capacity, const SolutionRanking& ranking)
    : capacity_(capacity), ranking_(ranking) {
  if (capacity == 0 || capacity > kMaxSolutions) {
    throw std::invalid_argument("SolutionList: capacity must be in [1, kMaxSolutions]");
  }
}

double SolutionList::score_of(const TestedGrasp& grasp,
                              const Pose& X_ObjectHandNow) const noexcept {
  const Pose X_ObjectHandSolution = from_row_major(grasp.solution.X_ObjectHand);
  const ApproachDistance distance =
      distance_outside_approach(X_ObjectHandNow, X_ObjectHandSolution, ranking_.approach_axis_Hand);
  const double effective_distance =
      distance.ahead ? distance.value : distance.value * (1.0 + ranking_.behind_penalty);
  return ranking_.quality_weight * grasp.solution.epsilon - effective_distance;
}

bool SolutionList::is_duplicate(const TestedGrasp& a, const TestedGrasp& b) const noexcept {
  const Pose X_ObjectA = from_row_major(a.solution.X_ObjectHand);
  const Pose X_ObjectB = from_row_major(b.solution.X_ObjectHand);
  const Pose X_AB = X_ObjectA.inverse() * X_ObjectB;
  if (X_AB.translation().norm() > ranking_.duplicate_translation_m) {
    return false;
  }
  if (std::abs(Eigen::AngleAxisd(X_AB.rotation()).angle()) > ranking_.duplicate_angle_rad) {
    return false;
  }
  const std::uint32_t dof_count = std::min(a.solution.dof_count, b.solution.dof_count);
  for (std::uint32_t i = 0; i < dof_count; ++i) {
    if (std::abs(a.solution.closed_dofs_rad[i] - b.solution.closed_dofs_rad[i]) >
        ranking_.duplicate_dof_rad) {
      return false;
    }
  }
  return true;
}

void SolutionList::sort_by_score() noexcept {
  // Insertion sort: at most kMaxSolutions entries, stable, no allocation.
  for (std::size_t i = 1; i < size_; ++i) {
    std::size_t j = i;
    while (j > 0 && entries_[j - 1].score < entries_[j].score) {
      std::swap(entries_[j - 1], entries_[j]);
      --j;
    }
  }
}

bool SolutionList::offer(const TestedGrasp& grasp, const Pose& X_ObjectHandNow) noexcept {
  const double new_score = score_of(grasp, X_ObjectHandNow);
  for (std::size_t i = 0; i < size_; ++i) {
    if (is_duplicate(entries_[i].grasp, grasp)) {
      if (grasp.solution.epsilon <= entries_[i].grasp.solution.epsilon) {
        return false;
      }
      entries_[i].grasp = grasp;
      entries_[i].grasp.solution.solution_id = next_solution_id_++;
      entries_[i].score = new_score;
      sort_by_score();
      return true;
    }
  }
  std::size_t slot = size_;
  if (size_ == capacity_) {
    // Full: entries are sorted, so the last one is the worst.
    if (new_score <= entries_[size_ - 1].score) {
      return false;
    }
    slot = size_ - 1;
  } else {
    ++size_;
  }
  entries_[slot].grasp = grasp;
  entries_[slot].grasp.solution.solution_id = next_solution_id_++;
  entries_[slot].score = new_score;
  sort_by_score();
  return true;
}

void SolutionList::rerank(const Pose& X_ObjectHandNow) noexcept {
  for (std::size_t i = 0; i < size_; ++i) {
    entries_[i].score = score_of(entries_[i].grasp, X_ObjectHandNow);
  }
  sort_by_score();
}

void SolutionList::fill(SolutionSnapshot& snapshot) const noexcept {
  snapshot.solution_count = static_cast<std::uint32_t>(size_);
  for (std::size_t i = 0; i < size_; ++i) {
    snapshot.solutions[i] = entries_[i].grasp.solution;
  }
}

}  // namespace planner::online
