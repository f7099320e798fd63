// The hand side of a handsim session, whichever hand it is: the simulated
// device(s) with their contact physics. Two rigs: the Barrett (puck emulator
// on the virtual CAN bus, whose host end, can_bus(), the controller assembly
// brings up with the real Barrett driver) and the simulated motors of hands
// without a CAN model (human, DLR, Robonaut), which come with their own
// HandActuator (own_actuator()). The runner sets the wrist pose and steps
// device() on the device thread.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
#include <span>

#include "firmware/controller_config.hpp"
#include "firmware/hand_limits.hpp"
#include "firmware/hand_posture.hpp"
#include "firmware/ports/hand_actuator.hpp"
#include "hal/can_bus.hpp"
#include "planner/core/pose.hpp"
#include "planner/models/hand_model.hpp"
#include "planner/models/object_model.hpp"
#include "sim/session_result.hpp"
#include "sim/stepped_device.hpp"

namespace sim {

// The simulated hand's posture (the firmware's type: the session reports
// record the simulated hand and the controller's measured one alike).
using HandPosture = firmware::HandPosture;

class SimulatedHandRig {
 public:
  virtual ~SimulatedHandRig() = default;

  virtual SteppedDevice& device() noexcept = 0;
  // The Barrett's CAN bus; false for simulated motors.
  virtual bool has_can() const noexcept = 0;
  // The host end of the hand's CAN bus (nullptr: no CAN model).
  virtual hal::CanBus* can_bus() noexcept { return nullptr; }
  // The actuator of a hand without a CAN model (nullptr for the Barrett).
  virtual firmware::HandActuator* own_actuator() noexcept { return nullptr; }

  // Device thread, before the devices step.
  virtual void set_hand_pose(const planner::Pose& X_ObjectHand) noexcept = 0;
  // Device thread.
  virtual HandPosture posture() const noexcept = 0;
  // The joint setpoints the motors are driven toward now, in model DOFs
  // (NaN where a DOF has none, e.g. while it closes on torque; no
  // breakaway records). Device thread.
  virtual HandPosture setpoints() const noexcept = 0;
  // Bits on the hand's CAN bus so far, nominal frame lengths (0: no CAN
  // model). Any thread.
  virtual std::uint64_t can_bits() const noexcept { return 0; }

  // Faults of the scenario (CAN hands only; false: this rig has no such part).
  // Device thread.
  virtual bool silence_puck(std::size_t /*puck*/) noexcept { return false; }
  virtual bool inject_bus_off() noexcept { return false; }
  // The silenced puck answers again; the bus is error-active again.
  virtual bool unsilence_puck() noexcept { return false; }
  virtual bool end_bus_off() noexcept { return false; }
  virtual bool set_puck_reply_delay(std::size_t /*puck*/, hal::TimeNs /*delay_ns*/) noexcept {
    return false;
  }
  // The host controller's state as SocketCAN's error frames would set it.
  virtual bool inject_bus_state(hal::CanBusState /*state*/) noexcept { return false; }
  // One frame from an ID no hand puck uses (the index picks which).
  virtual bool send_foreign_frame(std::uint64_t /*index*/) noexcept { return false; }
  // The host's next `cycles` position requests each block for stall_ns
  // (busy, on the calling RT thread). Any thread.
  virtual bool stall_host_sends(std::uint32_t /*cycles*/, hal::TimeNs /*stall_ns*/) noexcept {
    return false;
  }
  // The bus analyser keeps what follows this moment apart (the first fault).
  virtual void mark_fault(hal::TimeNs /*at_ns*/) noexcept {}

  // Device thread; call after the RT loop stopped or from its own thread in lockstep.
  virtual void mark_arm_time() noexcept {}
  // Fills the CAN, motor and contact figures at the end of a run.
  virtual void finish(SessionResult& result, double run_s) const = 0;
  // DOFs stopped on the object now (simulated motors only).
  virtual std::optional<std::uint32_t> dofs_stopped_on_object() const noexcept {
    return std::nullopt;
  }
};

// config: the controller's, for the bus analyser's limits (its safety
// envelope in the pucks' units).
std::unique_ptr<SimulatedHandRig> make_barrett_hand_rig(const planner::models::HandModel& hand,
                                                        const planner::models::ObjectModel& object,
                                                        const firmware::ControllerConfig& config);
std::unique_ptr<SimulatedHandRig> make_motor_hand_rig(
    const planner::models::HandModel& hand, const planner::models::ObjectModel& object,
    std::span<const double> tracking_speed_rad_per_s);

// The rig for `hand`: the Barrett CAN hand for the 4-DOF "barrett" model,
// simulated motors for any other, which track targets as fast as the
// configuration's safety envelope lets the firmware command them.
// Construct inside a models::OdeThreadScope on the device thread.
std::unique_ptr<SimulatedHandRig> make_hand_rig(const planner::models::HandModel& hand,
                                                const planner::models::ObjectModel& object,
                                                const firmware::ControllerConfig& config);

}  // namespace sim
