// Contacts for the simulated motors of any hand model: places the hand's
// links by the model's FK at given DOF values and the simulated wrist pose,
// and says which links touch the object or its support (ODE), so a DOF whose
// links touch can be stopped. The per-DOF link sets are the links each DOF's
// joints move (their subtrees). Construct and use on one thread, inside a
// models::OdeThreadScope.
#pragma once

#include <array>
#include <span>
#include <vector>

#include "planner/core/pose.hpp"
#include "planner/models/collision_world.hpp"
#include "planner/models/hand_model.hpp"
#include "planner/models/object_model.hpp"

namespace sim {

class DofContactPhysics {
 public:
  // Throws std::invalid_argument if the hand has more links than a LinkMask holds.
  DofContactPhysics(const planner::models::HandModel& hand,
                    const planner::models::ObjectModel& object);

  void set_hand_pose(const planner::Pose& X_ObjectHand) noexcept { X_ObjectHand_ = X_ObjectHand; }
  const planner::Pose& hand_pose() const noexcept { return X_ObjectHand_; }

  // The links DOF `dof` moves.
  planner::models::LinkMask dof_links(std::size_t dof) const noexcept { return dof_links_[dof]; }

  // Which of `links` touch the object or a support at the DOF values.
  // \note allocation-free
  planner::models::LinkMask touching_links(std::span<const double> dofs_rad,
                                           planner::models::LinkMask links) noexcept;

  std::uint64_t queries() const noexcept { return queries_; }

 private:
  const planner::models::HandModel& hand_;
  planner::models::CollisionWorld world_;
  std::vector<planner::models::LinkMask> dof_links_;
  planner::Pose X_ObjectHand_ = planner::Pose::Identity();
  std::vector<planner::Pose> X_ObjectLink_;
  std::array<planner::models::CollisionContact, 64> contacts_{};
  std::uint64_t queries_ = 0;
};

}  // namespace sim
