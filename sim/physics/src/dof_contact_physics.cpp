// Per-link contacts of any hand model against the object; see the header.
#include "sim/dof_contact_physics.hpp"

#include <stdexcept>

#include "link_touch_world.hpp"

namespace sim {

DofContactPhysics::DofContactPhysics(const planner::models::HandModel& hand,
                                     const planner::models::ObjectModel& object)
    : hand_(hand),
      world_(hand, object, detail::link_touch_world_options()),
      dof_links_(hand.dof_count(), 0),
      X_ObjectLink_(hand.link_count(), planner::Pose::Identity()) {
  if (hand.link_count() > 64) {
    throw std::invalid_argument("contact physics: hand '" + hand.name() +
                                "' has more than 64 links");
  }
  for (std::size_t dof = 0; dof < hand.dof_count(); ++dof) {
    for (const planner::models::JointCoupling& coupling : hand.dofs()[dof].joints) {
      const int child = hand.joints()[static_cast<std::size_t>(coupling.joint)].child_link;
      dof_links_[dof] |= planner::models::subtree_links(hand, child);
    }
  }
}

planner::models::LinkMask DofContactPhysics::touching_links(
    std::span<const double> dofs_rad, planner::models::LinkMask links) noexcept {
  if (links == 0) {
    return 0;
  }
  ++queries_;
  hand_.forward_kinematics(dofs_rad, X_ObjectHand_, X_ObjectLink_);
  planner::models::LinkMask touching = 0;
  const std::size_t count = world_.contacts(X_ObjectLink_, links, contacts_);
  for (std::size_t i = 0; i < count; ++i) {
    if (contacts_[i].link >= 0) {
      touching |= planner::models::LinkMask{1} << static_cast<unsigned>(contacts_[i].link);
    }
  }
  return touching;
}

}  // namespace sim
