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
      // A grasp that passed its hold check is not traded for an unchecked
      // near-copy (which might drop).
      const bool keep_checked =
          shown_only_held_ && entries_[i].grasp.hold_checked && !grasp.hold_checked;
      if (keep_checked || grasp.solution.epsilon <= entries_[i].grasp.solution.epsilon) {
        return false;
      }
      entries_[i].grasp = grasp;
      entries_[i].grasp.solution.solution_id = next_solution_id_++;
      entries_[i].score = new_score;
      entries_[i].hold_pending = false;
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
  entries_[slot].hold_pending = false;
  sort_by_score();
  return true;
}

std::size_t SolutionList::next_unchecked() const noexcept {
  for (std::size_t i = 0; i < size_; ++i) {
    if (entries_[i].grasp.hold_checked) {
      return kNone;  // what ranks below the grasp shown first would not be shown
    }
    if (!entries_[i].hold_pending) {
      return i;
    }
  }
  return kNone;
}

bool SolutionList::apply_hold_verdict(const TestedGrasp& checked) noexcept {
  for (std::size_t i = 0; i < size_; ++i) {
    Entry& entry = entries_[i];
    if (entry.grasp.solution.solution_id != checked.solution.solution_id) {
      continue;
    }
    if (checked.held) {
      entry.grasp.hold_checked = true;
      entry.grasp.held = true;
      entry.hold_pending = false;
      return true;
    }
    // Dropped: close the gap, keeping the order.
    for (std::size_t j = i + 1; j < size_; ++j) {
      entries_[j - 1] = entries_[j];
    }
    --size_;
    return true;
  }
  return false;
}

std::size_t SolutionList::best_shown() const noexcept {
  for (std::size_t i = 0; i < size_; ++i) {
    if (shown(entries_[i])) {
      return i;
    }
  }
  return kNone;
}

void SolutionList::rerank(const Pose& X_ObjectHandNow) noexcept {
  for (std::size_t i = 0; i < size_; ++i) {
    entries_[i].score = score_of(entries_[i].grasp, X_ObjectHandNow);
  }
  sort_by_score();
}

void SolutionList::fill(SolutionSnapshot& snapshot) const noexcept {
  std::size_t count = 0;
  for (std::size_t i = 0; i < size_; ++i) {
    if (shown(entries_[i])) {
      snapshot.solutions[count++] = entries_[i].grasp.solution;
    }
  }
  snapshot.solution_count = static_cast<std::uint32_t>(count);
}

}  // namespace planner::online
