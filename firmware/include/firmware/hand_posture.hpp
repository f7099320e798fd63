// A hand's posture in model DOFs, with the breakaway records (NaN while
// engaged, or not known: the controller's motor feedback has none) that the
// lift test, the scene export and the session reports need.
#pragma once

#include <array>
#include <cstddef>
#include <limits>
#include <span>

#include "firmware/hand_limits.hpp"

namespace firmware {

struct HandPosture {
  // Every joint engaged: what a posture says unless a breakaway is recorded.
  static constexpr std::array<double, kMaxHandDofs> kAllEngaged = [] {
    std::array<double, kMaxHandDofs> engaged{};
    engaged.fill(std::numeric_limits<double>::quiet_NaN());
    return engaged;
  }();

  std::size_t dof_count = 0;
  std::array<double, kMaxHandDofs> dofs_rad{};
  std::array<double, kMaxHandDofs> breakaway_at_rad = kAllEngaged;
  std::span<const double> dofs() const noexcept { return {dofs_rad.data(), dof_count}; }
  std::span<const double> breakaway() const noexcept {
    return {breakaway_at_rad.data(), dof_count};
  }
};

}  // namespace firmware
