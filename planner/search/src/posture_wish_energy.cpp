// The posture wish's energy term; see the header.
#include "planner/search/posture_wish_energy.hpp"

#include <algorithm>
#include <cmath>

namespace planner::search {

void PostureWishEnergy::set_wish(std::span<const double> amplitudes, std::uint32_t wished_mask,
                                 double weight, std::span<const double> scales) noexcept {
  wished_mask_ = 0;
  weight_ = std::isfinite(weight) ? std::max(weight, 0.0) : 0.0;
  const std::size_t count = std::min({amplitudes.size(), scales.size(), kMaxEigengrasps});
  for (std::size_t k = 0; k < count; ++k) {
    const bool wished = ((wished_mask >> k) & 1U) != 0;
    if (wished && std::isfinite(amplitudes[k]) && scales[k] > 0.0) {
      wish_[k] = amplitudes[k];
      inverse_scale_[k] = 1.0 / scales[k];
      wished_mask_ |= 1U << k;
    }
  }
}

double PostureWishEnergy::wish_term(std::span<const double> amplitudes) const noexcept {
  if (!has_wish()) {
    return 0.0;
  }
  double sum = 0.0;
  const std::size_t count = std::min(amplitudes.size(), kMaxEigengrasps);
  for (std::size_t k = 0; k < count; ++k) {
    if (((wished_mask_ >> k) & 1U) != 0) {
      const double off = (amplitudes[k] - wish_[k]) * inverse_scale_[k];
      sum += off * off;
    }
  }
  return weight_ * sum;
}

}  // namespace planner::search
