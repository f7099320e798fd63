// handsim's controller configuration; see the header.
#include "sim/sim_controller_config.hpp"

namespace sim {

firmware::ControllerConfig controller_config_for(const planner::models::HandModel& hand,
                                                 const UserWorld& world, double rate_hz) {
  firmware::ControllerConfig config;
  config.hand_model = hand.name();
  config.can_interface = "virtual";
  config.tracker.port = "simulated";
  config.input.device = "scripted";
  config.close_torque_nm = 0.4;  // handctl.yaml
  config.max_close_torque_nm = 0.6;
  config.rate_hz = rate_hz;
  config.mounting.X_WorldObject = world.X_WorldObject;
  config.mounting.X_WorldTracker = world.X_WorldTracker;
  config.mounting.X_SensorWrist = world.X_SensorWrist;
  config.mounting.X_WristHand = world.X_WristHand;
  const bool barrett = hand.name() == "barrett";
  for (const planner::models::Dof& dof : hand.dofs()) {
    firmware::DofConfig entry;
    entry.name = dof.name;
    // handctl.yaml's Barrett figures: fingers 2 rad/s, the spread 1 rad/s.
    const bool spread = barrett && dof.name == "spread";
    entry.limits = {dof.lower, dof.upper, spread ? 1.0 : 2.0, spread ? 20.0 : 40.0,
                    spread ? 0.01 : 0.02};
    entry.open_rad = dof.lower;
    // Only the Barrett spread keeps the grasp's value instead of opening.
    entry.opens_with_distance = !spread;
    config.dofs.push_back(entry);
  }
  config.interaction = config.interaction_params();
  return config;
}

}  // namespace sim
