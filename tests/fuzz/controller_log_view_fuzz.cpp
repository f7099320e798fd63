// Fuzzes the HIL's reader of handctl's log lines (sim::ControllerLogView, the
// scripted user's "screen"): any bytes, split into lines. Checks that it
// never counts more malformed records than lines, and that a grasp it
// offers as selected is whole and finite: the hand's DOF count, finite
// postures, a finite pose whose rotation is a rotation.
#include <cmath>
#include <cstddef>
#include <string_view>

#include "fuzz_entry_points.hpp"
#include "fuzz_support.hpp"
#include "planner/core/pose.hpp"
#include "sim/controller_log_view.hpp"

namespace hand_fuzz {

int controller_log_view_one_input(const std::uint8_t* data, std::size_t size) {
  constexpr std::uint32_t kDofs = 4;
  sim::ControllerLogView view(kDofs);
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  std::size_t lines = 0;
  std::size_t start = 0;
  while (start <= text.size()) {
    const std::size_t end = std::min(text.find('\n', start), text.size());
    view.read_line(text.substr(start, end - start));
    ++lines;
    start = end + 1;
  }
  check(view.malformed_records() <= lines);
  check(!view.armed() || view.ever_armed());
  if (const planner::online::GraspSolution* grasp = view.selected()) {
    check(grasp->dof_count == kDofs);
    for (std::uint32_t dof = 0; dof < kDofs; ++dof) {
      check(std::isfinite(grasp->pregrasp_dofs_rad[dof]) &&
            std::isfinite(grasp->closed_dofs_rad[dof]));
    }
    for (const double value : grasp->X_ObjectHand) {
      check(std::isfinite(value));
    }
    const planner::Pose pose = planner::from_row_major(grasp->X_ObjectHand);
    const planner::Matrix3 rotation = pose.linear();
    check((rotation.transpose() * rotation - planner::Matrix3::Identity()).cwiseAbs().maxCoeff() <
          1e-9);
    check(std::isfinite(grasp->epsilon));
  }
  return 0;
}

}  // namespace hand_fuzz

#ifndef HAND_FUZZ_NO_ENTRY_POINT
extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return hand_fuzz::controller_log_view_one_input(data, size);
}
#endif
