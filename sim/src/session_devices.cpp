// Device wiring shared by the session runners (see session_devices.hpp).
#include "session_devices.hpp"

#include <stdexcept>

#include "hal/status.hpp"
#include "session_parts.hpp"
#include "sim/scene_export.hpp"

namespace sim::detail {

SessionDevices::SessionDevices(const Scenario& scenario, const planner::models::HandModel& hand,
                               const planner::models::ObjectModel& object, const UserWorld& world,
                               const firmware::ControllerConfig& config, const hal::Clock& rt_clock,
                               hal::Clock& device_clock)
    : hand_(hand),
      object_(object),
      device_clock_(device_clock),
      rig_(make_hand_rig(hand, object, rt_clock, tracking_speeds(config))),
      commands_(rt_clock, 256),
      user_(scenario.user, approach_directions(scenario), world, commands_),
      pipe_(8192),
      tracker_simulator_(pipe_.device_end(), user_, tracker_config_for(scenario)),
      flock_(pipe_.host_end(), device_clock, drivers::flock::TrackerConfig{}),
      wrist_tracker_(flock_) {
  check_faults_fit(scenario, *rig_);
  rig_->set_hand_pose(user_.X_ObjectHand());
  tracker_simulator_.follow_rts_of(pipe_.device_end());
}

std::array<SteppedDevice*, 2> SessionDevices::stepped_devices() noexcept {
  return {&rig_->device(), &tracker_simulator_};
}

void SessionDevices::bring_up() {
  rig_->bring_up(device_clock_);
  if (flock_.start() != hal::Status::ok) {
    throw std::runtime_error("simulated Flock of Birds: start-up failed");
  }
  if (device_clock_.now_ns() >= kArmTimeNs) {
    throw std::runtime_error("device bring-up took longer than the fixed arming time");
  }
}

void SessionDevices::finish(SessionResult& result, double run_s) {
  result.approaches_tried = user_.approaches_tried();
  result.user_gave_up = user_.gave_up();
  rig_->finish(result, run_s);
  const drivers::flock::TrackerCounters tracker = flock_.counters();
  result.tracker_records = tracker.parser.records;
  result.tracker_resyncs = tracker.parser.resyncs;
  result.tracker_rejected_bytes = tracker.parser.bytes_dropped;
}

void SessionDevices::export_final_scene(const std::string& path) {
  if (path.empty()) {
    return;
  }
  const HandPosture posture = rig_->posture();
  export_scene_obj(path, hand_, object_, user_.X_ObjectHand(), posture.dofs(), posture.breakaway());
}

}  // namespace sim::detail
