// Which rig a hand gets; see the header.
#include "sim/simulated_hand_rig.hpp"

namespace sim {

std::unique_ptr<SimulatedHandRig> make_hand_rig(const planner::models::HandModel& hand,
                                                const planner::models::ObjectModel& object,
                                                std::span<const double> tracking_speed_rad_per_s) {
  if (hand.name() == "barrett" && hand.dof_count() == 4) {
    return make_barrett_hand_rig(hand, object);
  }
  return make_motor_hand_rig(hand, object, tracking_speed_rad_per_s);
}

}  // namespace sim
