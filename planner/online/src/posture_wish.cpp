// The posture wish's helpers; see the header.
#include "planner/online/posture_wish.hpp"

#include <algorithm>
#include <cmath>

#include "planner/models/hand_model.hpp"

namespace planner::online {

EigengraspBasis eigengrasp_basis_of(const models::HandModel& hand) {
  EigengraspBasis basis;
  const models::EigengraspSet& set = hand.eigengrasps();
  if (hand.dof_count() > kMaxSolutionDofs || set.eigengrasps.size() > kMaxSolutionAmplitudes ||
      set.origin.size() != hand.dof_count()) {
    return basis;
  }
  basis.dof_count = static_cast<std::uint32_t>(hand.dof_count());
  basis.eigengrasp_count = static_cast<std::uint32_t>(set.eigengrasps.size());
  std::copy(set.origin.begin(), set.origin.end(), basis.origin_rad.begin());
  for (std::size_t k = 0; k < set.eigengrasps.size(); ++k) {
    const models::Eigengrasp& eigengrasp = set.eigengrasps[k];
    std::copy_n(eigengrasp.direction.begin(),
                std::min(eigengrasp.direction.size(), hand.dof_count()),
                basis.direction[k].begin());
    basis.min_amplitude[k] = eigengrasp.min_amplitude;
    basis.max_amplitude[k] = eigengrasp.max_amplitude;
  }
  return basis;
}

double wish_distance(const PostureWish& wish, std::span<const double> amplitudes) noexcept {
  double sum = 0.0;
  std::size_t wished = 0;
  const std::size_t count = std::min<std::size_t>(amplitudes.size(), kMaxSolutionAmplitudes);
  for (std::size_t k = 0; k < count; ++k) {
    const double scale = wish.scales[k];
    if (!wish.wishes(k) || !(scale > 0.0)) {
      continue;
    }
    const double off = (amplitudes[k] - wish.amplitudes[k]) / scale;
    sum += off * off;
    ++wished;
  }
  return wished == 0 ? 0.0 : std::sqrt(sum / static_cast<double>(wished));
}

void wished_dofs(const PostureWish& wish, const EigengraspBasis& basis,
                 std::span<double> dofs_rad) noexcept {
  const std::size_t dofs = std::min<std::size_t>(dofs_rad.size(), basis.dof_count);
  for (std::size_t i = 0; i < dofs; ++i) {
    double value = basis.origin_rad[i];
    for (std::size_t k = 0; k < basis.eigengrasp_count; ++k) {
      if (wish.wishes(k)) {
        value += wish.amplitudes[k] * basis.direction[k][i];
      }
    }
    dofs_rad[i] = value;
  }
}

}  // namespace planner::online
