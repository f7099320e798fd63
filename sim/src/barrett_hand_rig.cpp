// The Barrett hand rig: the real Barrett driver (HandSetup bring-up and HI,
// then HandLink under BarrettHandActuator) on the virtual CAN bus with the
// puck emulator and its finger-contact physics.
#include <algorithm>
#include <cmath>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "drivers/barrett/hand_link.hpp"
#include "drivers/barrett/hand_setup.hpp"
#include "firmware/barrett_hand_actuator.hpp"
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
  BarrettHandRig(const planner::models::HandModel& hand, const planner::models::ObjectModel& object,
                 const hal::Clock& rt_clock)
      : rt_clock_(rt_clock),
        bus_(2),
        host_bus_(bus_.endpoint(0)),
        emulator_(bus_.endpoint(1), BarrettEmulatorConfig{}),
        physics_(hand, object) {
    emulator_.set_contact_hook(&physics_);
  }

  void bring_up(hal::Clock& clock) override {
    drivers::barrett::HandSetup setup(host_bus_, clock);
    std::vector<drivers::barrett::NodeInfo> found;
    std::string problem;
    if (setup.bring_up(found, problem) != hal::Status::ok) {
      throw std::runtime_error("simulated Barrett hand: bring-up failed: " + problem);
    }
    if (setup.initialise_hand() != hal::Status::ok) {
      throw std::runtime_error("simulated Barrett hand: HI (initialise) failed");
    }
    table_ = setup.hand_table();
    link_ = std::make_unique<drivers::barrett::HandLink>(host_bus_, rt_clock_, table_,
                                                         drivers::barrett::HandLinkConfig{});
    actuator_ = std::make_unique<firmware::BarrettHandActuator>(*link_, host_bus_, table_,
                                                                firmware::BarrettActuatorConfig{});
  }

  SteppedDevice& device() noexcept override { return emulator_; }
  bool has_can() const noexcept override { return true; }
  firmware::HandActuator& actuator() noexcept override { return *actuator_; }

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
  void mark_arm_time() noexcept override { bits_at_arm_ = host_bus_.bits(); }

  void finish(SessionResult& result, double run_s) const override {
    const hal::CanCounters can = host_bus_.counters();
    result.has_can = true;
    result.can_frames_tx = can.frames_tx;
    result.can_frames_rx = can.frames_rx;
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
  const hal::Clock& rt_clock_;
  VirtualCanBus bus_;
  BusLoadMeter host_bus_;
  BarrettHandEmulator emulator_;
  HandObjectPhysics physics_;
  drivers::barrett::PropertyTable table_{};
  std::unique_ptr<drivers::barrett::HandLink> link_;
  std::unique_ptr<firmware::BarrettHandActuator> actuator_;
  std::uint64_t bits_at_arm_ = 0;
  std::size_t silent_puck_ = barrett::kPuckCount;  // none
};

}  // namespace

std::unique_ptr<SimulatedHandRig> make_barrett_hand_rig(const planner::models::HandModel& hand,
                                                        const planner::models::ObjectModel& object,
                                                        const hal::Clock& rt_clock) {
  return std::make_unique<BarrettHandRig>(hand, object, rt_clock);
}

}  // namespace sim
