// What a stage-2 tester reports for one candidate: the closed grasp, its
// contacts and quality, and how the closing went. Plain fixed-size data so it
// can travel back to the planner thread through a lock-free queue.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <type_traits>

#include "planner/online/solution_snapshot.hpp"

namespace planner::online {

// A Barrett grasp has 3-12 contacts; 24 covers the human hand model.
inline constexpr std::size_t kMaxGraspContacts = 24;

struct GraspContactRecord {
  std::array<double, 3> position_m{};  // object frame
  std::array<double, 3> normal{};      // object frame, pointing into the object
  std::int32_t link_index = -1;        // hand link touching (-1: palm)
  double penetration_m = 0.0;
  double friction_coefficient = 0.0;
  bool soft = false;  // soft-finger model on this contact
};

// Why a closing ended: a capped closing is reported, never silent.
enum class ClosingStatus : std::uint8_t {
  kConverged = 0,      // every DOF stopped by contact or its limit
  kStepCapReached,     // the per-closing step cap stopped it
  kTimeBudgetReached,  // the per-closing time budget stopped it
  kInvalidStart,       // the pre-grasp was already in collision
};

struct TestedGrasp {
  GraspSolution solution{};  // what goes into the snapshot
  std::array<GraspContactRecord, kMaxGraspContacts> contacts{};
  std::uint32_t contact_count = 0;
  // Per DOF, the value at which its proximal link broke away (NaN if never):
  // with closed_dofs_rad it gives the closed joint values.
  std::array<double, kMaxSolutionDofs> breakaway_at{};
  bool force_closure = false;
  bool accepted = false;  // force closure and epsilon above the threshold
  // Force closure above the threshold but rejected by the volumetric
  // validity check (a link deeper than the bound inside the object).
  bool invalid_posture = false;
  double deepest_link_penetration_m = 0.0;  // from that check, when it ran
  // The hold check (GraspTester::check_hold) ran on this accepted grasp,
  // and its verdict; with the check on, only held grasps are shown.
  bool hold_checked = false;
  bool held = false;
  ClosingStatus closing_status = ClosingStatus::kConverged;
  // Extra closings of perturbed copies (GraspRefinementConfig) this test
  // ran, and whether the grasp reported is one of them.
  std::uint32_t refinement_closings = 0;
  bool refined = false;
  std::uint64_t candidate_id = 0;
  // The candidate's target_generation: which wrist target it was found for.
  std::uint64_t target_generation = 0;
  std::int64_t tested_at_ns = 0;  // planner clock when the test finished
};

static_assert(std::is_trivially_copyable_v<TestedGrasp>);

}  // namespace planner::online
