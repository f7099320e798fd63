// The hand's eigengrasps as the RT loop needs them to turn the user's
// posture wish (PostureWish, solution_snapshot.hpp; issue 16 §1) into a
// posture or to compare a solution with it: plain fixed-size data, copied
// into the loop's configuration.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <span>
#include <type_traits>

#include "planner/online/solution_snapshot.hpp"

namespace planner::models {
class HandModel;
}

namespace planner::online {

// A fixed-size copy of a hand's eigengrasps (DOFs = origin + sum_k a_k e_k).
struct EigengraspBasis {
  std::uint32_t dof_count = 0;
  std::uint32_t eigengrasp_count = 0;
  std::array<double, kMaxSolutionDofs> origin_rad{};
  std::array<std::array<double, kMaxSolutionDofs>, kMaxSolutionAmplitudes> direction{};
  std::array<double, kMaxSolutionAmplitudes> min_amplitude{};
  std::array<double, kMaxSolutionAmplitudes> max_amplitude{};
};

static_assert(std::is_trivially_copyable_v<EigengraspBasis>);

// Configuration time. An empty basis (no eigengrasps) for a hand with more
// DOFs or eigengrasps than the fixed sizes hold.
EigengraspBasis eigengrasp_basis_of(const models::HandModel& hand);

// How far a posture's amplitudes are from the wish: the root mean square,
// over the wished eigengrasps, of the difference divided by the wish's
// scale (in the user's channel units: 1 = the whole channel's span off).
// 0 with no wish.
// \note real-time safe
double wish_distance(const PostureWish& wish, std::span<const double> amplitudes) noexcept;

// The wished posture: origin + sum of the wished amplitudes' directions,
// the others at 0 (the origin's). Writes basis.dof_count values.
// \note real-time safe
void wished_dofs(const PostureWish& wish, const EigengraspBasis& basis,
                 std::span<double> dofs_rad) noexcept;

}  // namespace planner::online
