// The best N unique pre-grasps found by stage 1, sorted by energy (best
// first); stage 2 reads it. Capacity is fixed at construction.
//
// Uniqueness is measured on what stage 2 will use, the object-relative wrist
// pose and the posture, so re-targeting the search does not change it:
//   distance = max(|translation| / length_scale_m, 0.5 * |rotation angle| / pi,
//                  max_i |delta amplitude_i| / range_i).
// A new pre-grasp within uniqueness_distance of a stored one replaces it if
// better and is dropped otherwise (the reference's rule); a unique one enters
// if there is room or it beats the worst.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "planner/core/pose.hpp"
#include "planner/search/search_state.hpp"

namespace planner::search {

struct Candidate {
  std::uint64_t id = 0;  // unique per planner, increasing: tells a consumer what is new
  SearchState state;     // the search variables that produced it
  std::size_t eigengrasp_count = 0;
  Pose X_ObjectHand = Pose::Identity();
  double energy = 0.0;
  std::uint64_t found_at_evaluation = 0;

  std::span<const double> amplitudes() const { return {state.values.data(), eigengrasp_count}; }
};

struct CandidateBufferConfig {
  std::size_t capacity = 20;
  double uniqueness_distance = 0.4;  // the reference on-line planner's value
  double length_scale_m = 0.2;       // the reference's fallback when no object radius is set
};

class CandidateBuffer {
 public:
  // amplitude_ranges: range of each eigengrasp amplitude, for the posture
  // part of the distance.
  CandidateBuffer(const CandidateBufferConfig& config, std::span<const double> amplitude_ranges);

  // Returns true when the buffer changed. \note real-time safe.
  bool offer(const Candidate& candidate) noexcept;

  void clear() noexcept { size_ = 0; }
  std::span<const Candidate> candidates() const { return {slots_.data(), size_}; }
  const Candidate& operator[](std::size_t index) const { return slots_[index]; }  // 0 = best
  std::size_t size() const { return size_; }
  std::size_t capacity() const { return slots_.size(); }
  bool full() const { return size_ == slots_.size(); }
  // Energy a unique newcomer must beat; +inf while the buffer has room.
  double admission_energy() const;
  // Bumped on every change, so a consumer can poll cheaply.
  std::uint64_t generation() const { return generation_; }

  double distance(const Candidate& a, const Candidate& b) const noexcept;

 private:
  void erase(std::size_t index) noexcept;
  void insert_sorted(const Candidate& candidate) noexcept;

  CandidateBufferConfig config_;
  std::array<double, kMaxEigengrasps> amplitude_ranges_{};
  std::size_t amplitude_count_;
  std::vector<Candidate> slots_;  // sized once in the constructor, never resized
  std::size_t size_ = 0;
  std::uint64_t generation_ = 0;
};

}  // namespace planner::search
