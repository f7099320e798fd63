// Stage 1's side of the candidate hand-off: a fixed-capacity buffer kept
// sorted by energy. When it is full the worst candidate is dropped (and
// counted), so stage 1 never waits for the testers.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "planner/online/candidate.hpp"

namespace planner::online {

class CandidateOutbox {
 public:
  // Allocates the storage; nothing allocates afterwards.
  explicit CandidateOutbox(std::size_t capacity);

  // Inserts in energy order, stamped with the current target generation.
  // If the buffer is full, the worst of the capacity+1 candidates is dropped
  // (possibly `candidate` itself). \note real-time safe
  void push(const CandidatePreGrasp& candidate) noexcept;

  // Removes and returns the best (lowest energy) candidate; false if empty.
  // \note real-time safe
  bool pop_best(CandidatePreGrasp& best) noexcept;

  // Puts back a candidate just taken with pop_best (the queue was full).
  // It keeps its target generation. \note real-time safe
  void push_back_best(const CandidatePreGrasp& candidate) noexcept { insert(candidate); }

  // What push() stamps from now on: candidates found after a re-target are
  // for the new target, those already waiting keep the one they were for.
  void set_target_generation(std::uint64_t generation) noexcept { target_generation_ = generation; }

  void clear() noexcept { size_ = 0; }
  std::size_t size() const noexcept { return size_; }
  std::size_t capacity() const noexcept { return slots_.size(); }
  bool empty() const noexcept { return size_ == 0; }
  // Candidates dropped because the buffer was full, since construction.
  std::uint64_t dropped() const noexcept { return dropped_; }
  // Energy-ordered view, best first.
  const CandidatePreGrasp& operator[](std::size_t i) const noexcept { return slots_[i]; }

 private:
  void insert(const CandidatePreGrasp& candidate) noexcept;

  std::vector<CandidatePreGrasp> slots_;  // sorted ascending by energy in [0, size_)
  std::size_t size_ = 0;
  std::uint64_t dropped_ = 0;
  std::uint64_t target_generation_ = 0;
};

}  // namespace planner::online
