// The user's posture wish in the stage-1 energy (issue 16 §1): the search's
// own energy plus weight * sum_k ((a_k - wish_k) / scale_k)^2 over the wished
// eigengrasps k (scale_k: the amplitude per unit of the user's channel). The walk then settles near
// the wished posture where that is a potential grasp too, while a posture that fits the object
// better can still win (paper §5: "the user-specified posture does not need to match the grasped
// object perfectly"). For scale: the potential quality lies in about [-2, 0) with potential
// closure, so weight 1 and the whole channel's span off costs as much as 1 of potential epsilon.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <span>

#include "planner/search/search_state.hpp"
#include "planner/search/state_evaluation.hpp"

namespace planner::search {

class PostureWishEnergy final : public SearchEnergy {
 public:
  explicit PostureWishEnergy(SearchEnergy& base) noexcept : base_(base) {}

  // amplitudes[k] counts where bit k of wished_mask is set; scales[k] (> 0)
  // is what one unit off costs. weight 0 or mask 0: no wish.
  // \note real-time safe
  void set_wish(std::span<const double> amplitudes, std::uint32_t wished_mask, double weight,
                std::span<const double> scales) noexcept;
  bool has_wish() const noexcept { return wished_mask_ != 0 && weight_ > 0.0; }
  bool wishes(std::size_t eigengrasp) const noexcept {
    return has_wish() && eigengrasp < kMaxEigengrasps && ((wished_mask_ >> eigengrasp) & 1U) != 0;
  }

  // The wished amplitude of a wished eigengrasp.
  double wished_amplitude(std::size_t eigengrasp) const noexcept { return wish_[eigengrasp]; }

  // The wish's term alone for these amplitudes.
  double wish_term(std::span<const double> amplitudes) const noexcept;

  double energy(const HandPlacement& placement) noexcept override {
    return base_.energy(placement) + wish_term(placement.amplitudes);
  }

 private:
  SearchEnergy& base_;
  std::array<double, kMaxEigengrasps> wish_{};
  std::array<double, kMaxEigengrasps> inverse_scale_{};
  std::uint32_t wished_mask_ = 0;
  double weight_ = 0.0;
};

}  // namespace planner::search
