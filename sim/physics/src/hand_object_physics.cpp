// Finger contacts of the emulated Barrett hand against the object; see the header.
#include "sim/hand_object_physics.hpp"

#include <cmath>
#include <stdexcept>

#include "link_touch_world.hpp"

namespace sim {

BarrettPosture barrett_posture(const BarrettHandEmulator& emulator) noexcept {
  using namespace barrett_units;
  BarrettPosture posture;
  posture.dofs_rad[0] = emulator.spread_angle_rad();
  for (std::size_t finger = 0; finger < 3; ++finger) {
    const PuckJointModel& joint = emulator.joint(finger);
    posture.dofs_rad[finger + 1] = joint.motor_counts() * kRadPerMotorCount / kFingerInnerRatio;
    posture.breakaway_at_rad[finger + 1] =
        joint.broken_away() ? joint.finger_angles().inner_rad : std::nan("");
  }
  posture.breakaway_at_rad[0] = std::nan("");
  return posture;
}

HandObjectPhysics::HandObjectPhysics(const planner::models::HandModel& hand,
                                     const planner::models::ObjectModel& object)
    : hand_(hand),
      world_(hand, object, detail::link_touch_world_options()),
      dofs_(hand.dof_count(), 0.0),
      joints_(hand.joint_count(), 0.0),
      X_ObjectLink_(hand.link_count(), planner::Pose::Identity()) {
  if (hand.dof_count() != 4) {
    throw std::invalid_argument("hand/object physics: '" + hand.name() +
                                "' is not a 4-DOF Barrett hand");
  }
  for (std::size_t finger = 0; finger < 3; ++finger) {
    const planner::models::Dof& dof = hand.dofs()[finger + 1];
    if (dof.joints.size() < 2) {
      throw std::invalid_argument("hand/object physics: DOF '" + dof.name +
                                  "' has no proximal and distal joint");
    }
    FingerLinks& links = fingers_[finger];
    links.proximal_joint = dof.joints[0].joint;
    links.distal_joint = dof.joints[1].joint;
    const int proximal_link =
        hand.joints()[static_cast<std::size_t>(links.proximal_joint)].child_link;
    const int distal_link = hand.joints()[static_cast<std::size_t>(links.distal_joint)].child_link;
    links.distal_links = planner::models::subtree_links(hand, distal_link);
    links.proximal_links =
        planner::models::subtree_links(hand, proximal_link) & ~links.distal_links;
  }
}

FingerContact HandObjectPhysics::finger_contact(std::size_t finger_index,
                                                const FingerLinkAngles& angles) noexcept {
  FingerContact contact;
  if (finger_index >= fingers_.size()) {
    return contact;
  }
  ++queries_;
  LastQuery& last = last_[finger_index];
  // The same inputs give the same answer: exact comparison, no tolerance.
  if (last.valid && last.angles.inner_rad == angles.inner_rad &&
      last.angles.fingertip_rad == angles.fingertip_rad && last.spread_rad == spread_rad_ &&
      last.X_ObjectHand.matrix() == X_ObjectHand_.matrix()) {
    ++repeated_;
    if (last.contact.inner_link_held || last.contact.fingertip_held) {
      ++contacts_;
    }
    return last.contact;
  }
  const FingerLinks& links = fingers_[finger_index];
  dofs_[0] = spread_rad_;
  for (std::size_t finger = 0; finger < 3; ++finger) {
    dofs_[finger + 1] = angles.inner_rad;  // the other fingers' links are not asked about
  }
  hand_.dofs_to_joints(dofs_, joints_);
  joints_[static_cast<std::size_t>(links.proximal_joint)] = angles.inner_rad;
  joints_[static_cast<std::size_t>(links.distal_joint)] = angles.fingertip_rad;
  hand_.forward_kinematics_joints(joints_, X_ObjectHand_, X_ObjectLink_);
  contact.inner_link_held = world_.hand_collides(X_ObjectLink_, links.proximal_links);
  contact.fingertip_held = world_.hand_collides(X_ObjectLink_, links.distal_links);
  if (contact.inner_link_held || contact.fingertip_held) {
    ++contacts_;
  }
  last = LastQuery{true, angles, X_ObjectHand_, spread_rad_, contact};
  return contact;
}

}  // namespace sim
