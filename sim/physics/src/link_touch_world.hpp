// The collision-world options of the simulator's "does this link touch the
// object?" hooks (Barrett emulator physics and simulated motors alike).
#pragma once

#include "planner/models/collision_world.hpp"

namespace sim::detail {

inline planner::models::CollisionWorldOptions link_touch_world_options() {
  planner::models::CollisionWorldOptions options;
  // One contact per link/body pair is enough to say the link touches.
  options.max_contacts_per_pair = 1;
  // Finger-finger contact is not answered here: the Barrett puck's own stall
  // (TSTOP) stops a finger jammed on another, and simulated motors do not
  // model it.
  options.check_self_collision = false;
  options.include_obstacles = true;
  return options;
}

}  // namespace sim::detail
