// Directly driven DOFs that stop on contact; see the header.
#include "sim/simulated_motor_hand.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace sim {

namespace {

// Below this a DOF counts as at its target or limit (not moving).
constexpr double kSettled_rad = 1e-6;

}  // namespace

SimulatedMotorHand::SimulatedMotorHand(const planner::models::HandModel& hand,
                                       DofContactPhysics& physics, MotorHandLink& link,
                                       std::span<const double> tracking_speed_rad_per_s,
                                       std::span<const double> start_rad)
    : hand_(hand),
      physics_(physics),
      link_(link),
      speed_rad_per_s_(tracking_speed_rad_per_s.begin(), tracking_speed_rad_per_s.end()),
      dofs_rad_(start_rad.begin(), start_rad.end()),
      previous_rad_(start_rad.begin(), start_rad.end()),
      stopped_on_contact_(hand.dof_count(), false) {
  if (speed_rad_per_s_.size() != hand.dof_count() || dofs_rad_.size() != hand.dof_count() ||
      hand.dof_count() > firmware::kMaxHandDofs) {
    throw std::invalid_argument("simulated motors of '" + hand.name() +
                                "': one speed and one start value per DOF needed");
  }
  command_.dof_count = static_cast<std::uint32_t>(hand.dof_count());
}

std::uint32_t SimulatedMotorHand::dofs_stopped_on_contact() const noexcept {
  return static_cast<std::uint32_t>(
      std::count(stopped_on_contact_.begin(), stopped_on_contact_.end(), true));
}

void SimulatedMotorHand::step(hal::TimeNs now_ns) noexcept {
  if (const MotorCommand* fresh = link_.commands.read(); fresh != nullptr) {
    if (fresh->sequence != command_.sequence) {
      // A close starts with no DOF stopped; the hold after it keeps the record.
      if (fresh->mode == MotorMode::close && command_.mode != MotorMode::close) {
        std::fill(stopped_on_contact_.begin(), stopped_on_contact_.end(), false);
      }
      command_ = *fresh;
    }
  }
  const double dt_s = last_step_ns_ < 0 ? 0.0 : static_cast<double>(now_ns - last_step_ns_) * 1e-9;
  last_step_ns_ = now_ns;
  advance(dt_s);

  MotorState& state = link_.state.writer_slot();
  state.mode = command_.mode;
  state.dof_count = static_cast<std::uint32_t>(dofs_rad_.size());
  std::copy(dofs_rad_.begin(), dofs_rad_.end(), state.position_rad.begin());
  state.moving = moving_;
  state.time_ns = now_ns;
  state.sequence = ++state_sequence_;
  link_.state.publish();
}

void SimulatedMotorHand::advance(double dt_s) noexcept {
  moving_ = false;
  if (command_.mode == MotorMode::idle || command_.mode == MotorMode::hold || dt_s <= 0.0) {
    return;
  }
  const auto& dofs = hand_.dofs();
  planner::models::LinkMask closing_links = 0;
  for (std::size_t i = 0; i < dofs_rad_.size(); ++i) {
    previous_rad_[i] = dofs_rad_[i];
    double wanted = dofs_rad_[i];
    double speed = speed_rad_per_s_[i];
    if (command_.mode == MotorMode::position) {
      wanted = command_.targets_rad[i];
    } else if (dofs[i].closing_velocity_per_s != 0.0 && !stopped_on_contact_[i]) {
      wanted = dofs[i].closing_velocity_per_s > 0.0 ? dofs[i].upper : dofs[i].lower;
      speed = std::abs(dofs[i].closing_velocity_per_s);
    }
    wanted = std::clamp(wanted, dofs[i].lower, dofs[i].upper);
    const double max_step = speed * dt_s;
    dofs_rad_[i] += std::clamp(wanted - dofs_rad_[i], -max_step, max_step);
    const double moved = dofs_rad_[i] - previous_rad_[i];
    if (std::abs(wanted - dofs_rad_[i]) > kSettled_rad) {
      moving_ = true;
    }
    // Only moves toward closing can run into the object.
    if (moved * dofs[i].closing_velocity_per_s > 0.0) {
      closing_links |= physics_.dof_links(i);
    }
  }
  const planner::models::LinkMask touching = physics_.touching_links(dofs_rad_, closing_links);
  if (touching == 0) {
    return;
  }
  for (std::size_t i = 0; i < dofs_rad_.size(); ++i) {
    const double moved = dofs_rad_[i] - previous_rad_[i];
    if (moved * dofs[i].closing_velocity_per_s > 0.0 && (physics_.dof_links(i) & touching) != 0) {
      dofs_rad_[i] = previous_rad_[i];
      stopped_on_contact_[i] = true;
    }
  }
  // Still moving if any DOF moved and was not stopped.
  moving_ = false;
  for (std::size_t i = 0; i < dofs_rad_.size(); ++i) {
    if (dofs_rad_[i] != previous_rad_[i]) {
      moving_ = true;
    }
  }
}

}  // namespace sim
