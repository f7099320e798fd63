// A pre-grasp found by stage 1 (annealing), waiting for a stage-2 closing
// check. Plain data with fixed capacity so it can travel through lock-free
// queues (which need trivially copyable items) without allocating.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <type_traits>

#include "planner/core/pose.hpp"
#include "planner/online/solution_snapshot.hpp"

namespace planner::online {

struct CandidatePreGrasp {
  // Pose of the hand (palm) frame in the object frame, row-major 4x4.
  std::array<double, 16> X_ObjectHand_row_major{};
  // Pre-grasp posture in DOF space (the hand's actuated DOFs).
  std::array<double, kMaxSolutionDofs> dofs_rad{};
  std::uint32_t dof_count = 0;
  // Stage-1 energy (lower is better); the queue drops the highest first.
  double energy = 0.0;
  // Unique, increasing: lets tests and logs follow one candidate.
  std::uint64_t id = 0;
  // Which wrist re-targeting it was found for (counts up on every
  // re-target); the outbox sets it when stage 1 hands the candidate over.
  std::uint64_t target_generation = 0;

  Pose X_ObjectHand() const { return from_row_major(X_ObjectHand_row_major); }
  void set_X_ObjectHand(const Pose& X_ObjectHand) {
    X_ObjectHand_row_major = to_row_major(X_ObjectHand);
  }
};

static_assert(std::is_trivially_copyable_v<CandidatePreGrasp>);
static_assert(std::is_trivially_destructible_v<CandidatePreGrasp>);

}  // namespace planner::online
