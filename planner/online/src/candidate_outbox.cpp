// Sorted fixed-capacity candidate buffer (see candidate_outbox.hpp).
#include "planner/online/candidate_outbox.hpp"

#include <algorithm>
#include <stdexcept>

namespace planner::online {

CandidateOutbox::CandidateOutbox(std::size_t capacity) : slots_(capacity) {
  if (capacity == 0) {
    throw std::invalid_argument("CandidateOutbox: capacity must be at least 1");
  }
}

void CandidateOutbox::push(const CandidatePreGrasp& candidate) noexcept {
  CandidatePreGrasp stamped = candidate;
  stamped.target_generation = target_generation_;
  insert(stamped);
}

void CandidateOutbox::insert(const CandidatePreGrasp& candidate) noexcept {
  if (size_ == slots_.size()) {
    ++dropped_;
    if (candidate.energy >= slots_[size_ - 1].energy) {
      return;  // the newcomer is the worst: drop it
    }
    --size_;  // drop the current worst to make room
  }
  // Insertion into a short sorted array: capacity is small (tens).
  std::size_t position = size_;
  while (position > 0 && slots_[position - 1].energy > candidate.energy) {
    slots_[position] = slots_[position - 1];
    --position;
  }
  slots_[position] = candidate;
  ++size_;
}

bool CandidateOutbox::pop_best(CandidatePreGrasp& best) noexcept {
  if (size_ == 0) {
    return false;
  }
  best = slots_[0];
  std::copy(slots_.begin() + 1, slots_.begin() + static_cast<std::ptrdiff_t>(size_),
            slots_.begin());
  --size_;
  return true;
}

}  // namespace planner::online
