// Which rig a hand gets; see the header.
#include "sim/simulated_hand_rig.hpp"

#include <vector>

namespace sim {

std::unique_ptr<SimulatedHandRig> make_hand_rig(const planner::models::HandModel& hand,
                                                const planner::models::ObjectModel& object,
                                                const firmware::ControllerConfig& config) {
  if (hand.name() == "barrett" && hand.dof_count() == 4) {
    return make_barrett_hand_rig(hand, object, config);
  }
  std::vector<double> speeds_rad_per_s;
  for (const firmware::DofConfig& dof : config.dofs) {
    speeds_rad_per_s.push_back(dof.limits.max_velocity_rad_s);
  }
  return make_motor_hand_rig(hand, object, speeds_rad_per_s);
}

}  // namespace sim
