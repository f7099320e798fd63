// A hand's posture in model DOFs, with the breakaway records (NaN while
// engaged, or not known: the controller's motor feedback has none) that the
// lift test, the scene export and the session reports need.
#pragma once

#include <array>
#include <cstddef>
#include <span>

#include "firmware/hand_limits.hpp"

namespace firmware {

struct HandPosture {
  std::size_t dof_count = 0;
  std::array<double, kMaxHandDofs> dofs_rad{};
  std::array<double, kMaxHandDofs> breakaway_at_rad{};
  std::span<const double> dofs() const noexcept { return {dofs_rad.data(), dof_count}; }
  std::span<const double> breakaway() const noexcept {
    return {breakaway_at_rad.data(), dof_count};
  }
};

}  // namespace firmware
