// The controller configuration handsim gives the firmware: what handctl.yaml
// says for a Barrett on real hardware (DOF limits, velocities, close torque,
// interaction defaults), with the simulated world's mounting transforms. For
// hands other than the Barrett the DOFs come from the hand model.
#pragma once

#include "firmware/controller_config.hpp"
#include "planner/models/hand_model.hpp"
#include "sim/scripted_user.hpp"

namespace sim {

firmware::ControllerConfig controller_config_for(const planner::models::HandModel& hand,
                                                 const UserWorld& world, double rate_hz);

}  // namespace sim
