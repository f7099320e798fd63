#include "planner/search/candidate_buffer.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace planner::search {

CandidateBuffer::CandidateBuffer(const CandidateBufferConfig& config,
                                 std::span<const double> amplitude_ranges)
    : config_(config),
      amplitude_count_(std::min(amplitude_ranges.size(), kMaxEigengrasps)),
      slots_(std::max<std::size_t>(config.capacity, 1)) {
  for (std::size_t i = 0; i < amplitude_count_; ++i) {
    amplitude_ranges_[i] = amplitude_ranges[i];
  }
}

double CandidateBuffer::admission_energy() const {
  return full() ? slots_[size_ - 1].energy : std::numeric_limits<double>::infinity();
}

double CandidateBuffer::distance(const Candidate& a, const Candidate& b) const noexcept {
  const Pose X_AB = a.X_ObjectHand.inverse() * b.X_ObjectHand;
  const double translation = X_AB.translation().norm() / config_.length_scale_m;
  const double angle_rad = Eigen::AngleAxisd(Matrix3(X_AB.linear())).angle();
  double largest = std::max(translation, 0.5 * std::abs(angle_rad) / std::numbers::pi);
  for (std::size_t i = 0; i < amplitude_count_; ++i) {
    if (amplitude_ranges_[i] > 0.0) {
      largest =
          std::max(largest, std::abs(a.state.values[i] - b.state.values[i]) / amplitude_ranges_[i]);
    }
  }
  return largest;
}

void CandidateBuffer::erase(std::size_t index) noexcept {
  for (std::size_t i = index + 1; i < size_; ++i) {
    slots_[i - 1] = slots_[i];
  }
  --size_;
}

void CandidateBuffer::insert_sorted(const Candidate& candidate) noexcept {
  if (full()) {
    --size_;  // the worst makes room
  }
  std::size_t position = size_;
  while (position > 0 && slots_[position - 1].energy > candidate.energy) {
    slots_[position] = slots_[position - 1];
    --position;
  }
  slots_[position] = candidate;
  ++size_;
}

bool CandidateBuffer::offer(const Candidate& candidate) noexcept {
  // Any close neighbour at least as good makes the newcomer redundant.
  bool has_close_neighbour = false;
  for (std::size_t i = 0; i < size_; ++i) {
    if (distance(slots_[i], candidate) < config_.uniqueness_distance) {
      if (slots_[i].energy <= candidate.energy) {
        return false;
      }
      has_close_neighbour = true;
    }
  }
  if (has_close_neighbour) {
    // Better than every close neighbour: it replaces all of them.
    for (std::size_t i = size_; i-- > 0;) {
      if (distance(slots_[i], candidate) < config_.uniqueness_distance) {
        erase(i);
      }
    }
  } else if (full() && candidate.energy >= admission_energy()) {
    return false;
  }
  insert_sorted(candidate);
  ++generation_;
  return true;
}

}  // namespace planner::search
