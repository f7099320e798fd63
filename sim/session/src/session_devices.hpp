// The simulated devices of a handsim session (hand rig, Flock of Birds
// simulator on a serial pipe, scripted user and command input), wired the
// same way for lockstep and realtime; the controller assembly gets their
// host ends (devices()). Internal to sim_session.
#pragma once

#include <array>
#include <memory>
#include <string>

#include "firmware/controller_assembly.hpp"
#include "firmware/controller_config.hpp"
#include "hal/clock.hpp"
#include "planner/models/hand_model.hpp"
#include "planner/models/object_model.hpp"
#include "sim/flock_tracker_simulator.hpp"
#include "sim/scenario.hpp"
#include "sim/scripted_command_input.hpp"
#include "sim/scripted_posture_channel.hpp"
#include "sim/scripted_user.hpp"
#include "sim/serial_pipe.hpp"
#include "sim/session_result.hpp"
#include "sim/simulated_hand_rig.hpp"
#include "sim/stepped_device.hpp"

namespace sim::detail {

class SessionDevices {
 public:
  // rt_clock: what the RT side reads (the command input's event times).
  // It, hand and object must outlive this. Throws std::runtime_error when
  // the scenario's faults do not fit the hand.
  SessionDevices(const Scenario& scenario, const planner::models::HandModel& hand,
                 const planner::models::ObjectModel& object, const UserWorld& world,
                 const firmware::ControllerConfig& config, const hal::Clock& rt_clock);
  SessionDevices(const SessionDevices&) = delete;
  SessionDevices& operator=(const SessionDevices&) = delete;

  // What the device clock must step (its add_device), before bring-up.
  std::array<SteppedDevice*, 2> stepped_devices() noexcept;

  // The host ends for the controller assembly.
  firmware::AssemblyDevices devices() noexcept;

  SimulatedHandRig& rig() noexcept { return *rig_; }
  ScriptedUser& user() noexcept { return user_; }
  ScriptedCommandInput& commands() noexcept { return commands_; }
  // The scenario's posture channel, or nullptr.
  ScriptedPostureChannel* posture_channel() noexcept { return posture_.get(); }

  // The devices' and the user's measurements after run_s of armed time.
  void finish(SessionResult& result, double run_s);

  // The scene as it ends (hand, object, wrist pose) to an OBJ file; nothing
  // for an empty path.
  void export_final_scene(const std::string& path);

 private:
  const planner::models::HandModel& hand_;
  const planner::models::ObjectModel& object_;
  std::unique_ptr<SimulatedHandRig> rig_;
  ScriptedCommandInput commands_;
  ScriptedUser user_;
  SerialPipe pipe_;
  FlockTrackerSimulator tracker_simulator_;
  std::unique_ptr<ScriptedPostureChannel> posture_;
};

}  // namespace sim::detail
