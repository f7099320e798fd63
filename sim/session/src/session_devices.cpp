// Device wiring shared by the session runners (see session_devices.hpp).
#include "session_devices.hpp"

#include "session_parts.hpp"
#include "sim/scene_export.hpp"

namespace sim::detail {

SessionDevices::SessionDevices(const Scenario& scenario, const planner::models::HandModel& hand,
                               const planner::models::ObjectModel& object, const UserWorld& world,
                               const firmware::ControllerConfig& config, const hal::Clock& rt_clock)
    : hand_(hand),
      object_(object),
      rig_(make_hand_rig(hand, object, config)),
      commands_(rt_clock, 256),
      user_(scenario.user, approach_directions(scenario), world, commands_, scenario.seed),
      pipe_(8192),
      tracker_simulator_(pipe_.device_end(), user_, tracker_config_for(scenario)) {
  if (scenario.posture_channel) {
    // Its own random stream (from the seed), so no other device's changes.
    posture_ = std::make_unique<ScriptedPostureChannel>(
        rt_clock, *scenario.posture_channel, scenario.seed ^ 0x5EED'C4A7'0000'0001ULL, kArmTimeNs);
  }
  check_faults_fit(scenario, *rig_);
  rig_->set_hand_pose(user_.X_ObjectHand());
  tracker_simulator_.follow_rts_of(pipe_.device_end());
}

std::array<SteppedDevice*, 2> SessionDevices::stepped_devices() noexcept {
  return {&rig_->device(), &tracker_simulator_};
}

firmware::AssemblyDevices SessionDevices::devices() noexcept {
  return {rig_->can_bus(), rig_->own_actuator(), pipe_.host_end(), commands_, posture_.get()};
}

void SessionDevices::finish(SessionResult& result, double run_s) {
  result.approaches_tried = user_.approaches_tried();
  result.user_gave_up = user_.gave_up();
  result.retries = user_.retries();
  result.slips = user_.slips();
  rig_->finish(result, run_s);
}

void SessionDevices::export_final_scene(const std::string& path) {
  if (path.empty()) {
    return;
  }
  const HandPosture posture = rig_->posture();
  export_scene_obj(path, hand_, object_, user_.X_ObjectHand(), posture.dofs(), posture.breakaway());
}

}  // namespace sim::detail
