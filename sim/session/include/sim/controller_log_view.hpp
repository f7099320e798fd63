// What the HIL's scripted user (handsim-pucks --scenario) knows of handctl:
// it runs in another process, so it reads handctl's log lines ("log T event
// ..."), as the paper's user reads the planned grasp off the screen: whether
// the controller armed, the interaction state, and the grasp being
// pre-shaped (solution_selected, then its selected_grasp_* records).
// Configuration time and the emulator's loop; not real-time.
#pragma once

#include <cstdint>
#include <optional>
#include <string_view>

#include "firmware/interaction_state.hpp"
#include "planner/online/solution_snapshot.hpp"

namespace sim {

class ControllerLogView {
 public:
  // dof_count: the hand's DOFs; a grasp is complete once each has its record.
  explicit ControllerLogView(std::uint32_t dof_count) noexcept : dof_count_(dof_count) {}

  // One line of handctl's output; lines that are not log records are ignored,
  // log records of the events above that do not parse are counted, and so
  // are records with a number that is not finite or a solution id that is
  // not a whole number in [0, 2^53]: a selected grasp is always finite.
  void read_line(std::string_view line);

  bool armed() const noexcept { return armed_; }
  bool ever_armed() const noexcept { return ever_armed_; }
  firmware::InteractionState state() const noexcept { return state_; }
  // The latest grasp whose records all arrived; null before the first.
  const planner::online::GraspSolution* selected() const noexcept {
    return selected_ ? &*selected_ : nullptr;
  }
  std::uint64_t malformed_records() const noexcept { return malformed_; }

 private:
  std::uint32_t dof_count_;
  bool armed_ = false;
  bool ever_armed_ = false;
  firmware::InteractionState state_ = firmware::InteractionState::approach;
  std::optional<planner::online::GraspSolution> selected_;
  planner::online::GraspSolution pending_{};
  bool pending_open_ = false;
  bool pending_position_ = false;
  bool pending_rotation_ = false;
  std::uint32_t pending_dofs_ = 0;
  std::uint64_t malformed_ = 0;
};

}  // namespace sim
