// The Barrett hand rig: the puck emulator with its finger-contact physics on
// the virtual CAN bus; the controller assembly brings the host end up with
// the real Barrett driver (HandSetup, HandLink, BarrettHandActuator).
#include <algorithm>
#include <cmath>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "sim/barrett_hand_emulator.hpp"
#include "sim/bus_load_meter.hpp"
#include "sim/hand_object_physics.hpp"
#include "sim/simulated_hand_rig.hpp"
#include "sim/virtual_can_bus.hpp"

namespace sim {

namespace {

constexpr double kCanBitRate = 1'000'000.0;

class BarrettHandRig final : public SimulatedHandRig {
 public:
  BarrettHandRig(const planner::models::HandModel& hand, const planner::models::ObjectModel& object)
      : bus_(2),
        host_bus_(bus_.endpoint(0)),
        emulator_(bus_.endpoint(1), BarrettEmulatorConfig{}),
        physics_(hand, object) {
    emulator_.set_contact_hook(&physics_);
  }

  SteppedDevice& device() noexcept override { return emulator_; }
  bool has_can() const noexcept override { return true; }
  hal::CanBus* can_bus() noexcept override { return &host_bus_; }

  void set_hand_pose(const planner::Pose& X_ObjectHand) noexcept override {
    physics_.set_hand_pose(X_ObjectHand);
    physics_.set_spread_rad(emulator_.spread_angle_rad());
  }

  HandPosture posture() const noexcept override {
    const BarrettPosture barrett = barrett_posture(emulator_);
    HandPosture posture;
    posture.dof_count = barrett.dofs_rad.size();
    std::copy(barrett.dofs_rad.begin(), barrett.dofs_rad.end(), posture.dofs_rad.begin());
    std::copy(barrett.breakaway_at_rad.begin(), barrett.breakaway_at_rad.end(),
              posture.breakaway_at_rad.begin());
    return posture;
  }

  bool silence_puck(std::size_t puck) noexcept override {
    emulator_.set_puck_silent(puck, true);
    silent_puck_ = puck;
    return true;
  }
  bool inject_bus_off() noexcept override {
    bus_.endpoint(0).inject_state(hal::CanBusState::bus_off);
    return true;
  }
  bool unsilence_puck() noexcept override {
    if (silent_puck_ >= barrett::kPuckCount) {
      return false;
    }
    emulator_.set_puck_silent(silent_puck_, false);
    silent_puck_ = barrett::kPuckCount;
    return true;
  }
  bool end_bus_off() noexcept override {
    bus_.endpoint(0).inject_state(hal::CanBusState::error_active);
    return true;
  }
  void mark_arm_time() noexcept override { bits_at_arm_ = host_bus_.bits(); }

  void finish(SessionResult& result, double run_s) const override {
    result.has_can = true;  // the frame counts come from the controller's report
    result.can_bus_load =
        run_s > 0.0 ? static_cast<double>(host_bus_.bits() - bits_at_arm_) / (kCanBitRate * run_s)
                    : 0.0;
    result.motors_stopped = true;
    for (std::size_t puck = 0; puck < barrett::kPuckCount; ++puck) {
      if (puck != silent_puck_ && emulator_.property(puck, barrett::prop::MODE) !=
                                      static_cast<std::int32_t>(barrett::Mode::idle)) {
        result.motors_stopped = false;
      }
    }
  }

 private:
  VirtualCanBus bus_;
  BusLoadMeter host_bus_;
  BarrettHandEmulator emulator_;
  HandObjectPhysics physics_;
  std::uint64_t bits_at_arm_ = 0;
  std::size_t silent_puck_ = barrett::kPuckCount;  // none
};

}  // namespace

std::unique_ptr<SimulatedHandRig> make_barrett_hand_rig(
    const planner::models::HandModel& hand, const planner::models::ObjectModel& object) {
  return std::make_unique<BarrettHandRig>(hand, object);
}

}  // namespace sim
