// The rig of a hand without a CAN model: SimulatedMotorHand (directly driven
// DOFs stopping on contact) behind SimulatedMotorActuator.

#include <algorithm>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include "sim/dof_contact_physics.hpp"
#include "sim/motor_hand_link.hpp"
#include "sim/simulated_hand_rig.hpp"
#include "sim/simulated_motor_actuator.hpp"
#include "sim/simulated_motor_hand.hpp"

namespace sim {

namespace {

std::vector<double> open_posture(const planner::models::HandModel& hand) {
  std::vector<double> open;
  for (const planner::models::Dof& dof : hand.dofs()) {
    open.push_back(dof.lower);
  }
  return open;
}

class MotorHandRig final : public SimulatedHandRig {
 public:
  MotorHandRig(const planner::models::HandModel& hand, const planner::models::ObjectModel& object,
               std::span<const double> tracking_speed_rad_per_s)
      : physics_(hand, object),
        motors_(hand, physics_, link_, tracking_speed_rad_per_s, open_posture(hand)),
        actuator_(link_, hand) {}

  SteppedDevice& device() noexcept override { return motors_; }
  bool has_can() const noexcept override { return false; }
  firmware::HandActuator* own_actuator() noexcept override { return &actuator_; }

  void set_hand_pose(const planner::Pose& X_ObjectHand) noexcept override {
    physics_.set_hand_pose(X_ObjectHand);
  }

  HandPosture posture() const noexcept override {
    HandPosture posture;
    const std::span<const double> dofs = motors_.dofs_rad();
    posture.dof_count = dofs.size();
    std::copy(dofs.begin(), dofs.end(), posture.dofs_rad.begin());
    return posture;  // rigid DOFs: nothing breaks away (the default)
  }

  HandPosture setpoints() const noexcept override {
    HandPosture setpoints;
    setpoints.dof_count = motors_.dofs_rad().size();
    const MotorCommand& command = motors_.command();
    for (std::size_t dof = 0; dof < setpoints.dof_count; ++dof) {
      setpoints.dofs_rad[dof] = command.mode == MotorMode::position
                                    ? command.targets_rad[dof]
                                    : std::numeric_limits<double>::quiet_NaN();
    }
    return setpoints;
  }

  void finish(SessionResult& result, double /*run_s*/) const override {
    result.has_can = false;
    result.motors_stopped = motors_.mode() == MotorMode::idle;
  }
  std::optional<std::uint32_t> dofs_stopped_on_object() const noexcept override {
    return motors_.dofs_stopped_on_contact();
  }

 private:
  DofContactPhysics physics_;
  MotorHandLink link_;
  SimulatedMotorHand motors_;
  SimulatedMotorActuator actuator_;
};

}  // namespace

std::unique_ptr<SimulatedHandRig> make_motor_hand_rig(
    const planner::models::HandModel& hand, const planner::models::ObjectModel& object,
    std::span<const double> tracking_speed_rad_per_s) {
  return std::make_unique<MotorHandRig>(hand, object, tracking_speed_rad_per_s);
}

}  // namespace sim
