// The data the on-line planner and the RT loop exchange (DESIGN.md §2): the
// user's hand pose going to the planner, ranked grasp solutions coming back.
// Plain fixed-size structs so they fit a LatestValueBox: no pointers, no heap.
// Every pose in a box is a RowMajorPose (planner::to_row_major), in metres,
// object frame, in the planner's hand frame: the RT loop applies
// X_WristHand once, before the box, so the planner never sees the wrist.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <type_traits>

namespace planner::online {

// Enough for the 20-DOF human hand model; the Barrett uses 4.
inline constexpr std::size_t kMaxSolutionDofs = 20;
// Eigengrasps a solution's amplitudes and a posture wish can hold (the
// human hand's glove set has 6).
inline constexpr std::size_t kMaxSolutionAmplitudes = 8;
// GraspIt!'s on-line planner keeps the 10 nearest solutions (graspit-planner.md §1).
inline constexpr std::size_t kMaxSolutions = 10;

// The one pose type of the boxes: Eigen's Isometry3d is not trivially
// copyable, this is (converted once on each side: to_row_major before the
// box, from_row_major after it).
using RowMajorPose = std::array<double, 16>;
static_assert(std::is_trivially_copyable_v<RowMajorPose>);

inline constexpr RowMajorPose kIdentityPose{1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};

struct GraspSolution {
  std::uint64_t solution_id = 0;  // unique per planner run; stable while the solution lives
  std::uint32_t dof_count = 0;
  std::array<double, kMaxSolutionDofs> pregrasp_dofs_rad{};  // posture before closing
  std::array<double, kMaxSolutionDofs> closed_dofs_rad{};    // posture after closing on the object
  RowMajorPose X_ObjectHand = kIdentityPose;                 // hand pose of the grasp
  // The pre-grasp's eigengrasp amplitudes (least squares of its DOFs): how
  // near the user's posture wish it is.
  std::uint32_t amplitude_count = 0;
  std::array<double, kMaxSolutionAmplitudes> pregrasp_amplitudes{};
  double epsilon = 0.0;  // Ferrari-Canny epsilon of the closed grasp
  double volume = 0.0;   // grasp wrench space volume
};

struct SolutionSnapshot {
  std::uint64_t sequence = 0;             // incremented by the planner on every publish
  std::int64_t planner_heartbeat_ns = 0;  // planner's hal::Clock time at publish
  std::uint32_t solution_count = 0;       // valid entries at the front of solutions
  std::array<GraspSolution, kMaxSolutions> solutions{};
};

// The user's posture wish from the posture channels (firmware's
// posture_channel.hpp; issue 16 §1): desired eigengrasp amplitudes in the
// hand's units (as HandModel's amplitudes_to_dofs takes them); only the
// wished ones count. No wish while the channels are off or dead.
struct PostureWish {
  std::array<double, kMaxSolutionAmplitudes> amplitudes{};
  std::uint32_t wished_mask = 0;  // bit k: amplitudes[k] is wished
  // Amplitude per unit of the user's channel (the span its [0, 1] maps
  // onto, > 0): how far off the wish a posture is counts in these units.
  std::array<double, kMaxSolutionAmplitudes> scales{};
  // The planner's stage-1 energy adds weight * sum_k ((a_k - wish_k) / scale_k)^2.
  double weight = 0.0;
  // The channels' noise as estimated on line (standard deviation, channel
  // units, the largest channel's): the selection's hysteresis grows by it.
  double noise = 0.0;

  bool any() const noexcept { return wished_mask != 0; }
  bool wishes(std::size_t eigengrasp) const noexcept {
    return eigengrasp < kMaxSolutionAmplitudes && ((wished_mask >> eigengrasp) & 1U) != 0;
  }
};

// The user's hand now: the tracked wrist pose times X_WristHand.
struct HandPoseInput {
  RowMajorPose X_ObjectHand = kIdentityPose;
  std::int64_t time_ns = 0;  // tracker sample time on the controller's hal::Clock
  // The pose's uncertainty (standard deviation per axis) as the controller's
  // wrist filter estimates it: the planner widens what it counts as a new
  // approach by it, so noise does not restart the search.
  double position_sigma_m = 0.0;
  double angle_sigma_rad = 0.0;
  PostureWish posture_wish{};
};

static_assert(std::is_trivially_copyable_v<GraspSolution>);
static_assert(std::is_trivially_copyable_v<SolutionSnapshot>);
static_assert(std::is_trivially_copyable_v<PostureWish>);
static_assert(std::is_trivially_copyable_v<HandPoseInput>);

}  // namespace planner::online
