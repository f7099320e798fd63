// A hand model placed by a search state: DOF values from the eigengrasp
// amplitudes, link poses and virtual contacts in the object frame. The
// legality check and the energy share one PosedHand, so the forward
// kinematics runs once per placement (keyed by HandPlacement::placement_id).
// Buffers are sized at construction; place() never allocates.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "planner/models/hand_model.hpp"
#include "planner/search/approach_space.hpp"
#include "planner/search/state_evaluation.hpp"

namespace planner::search {

class PosedHand {
 public:
  explicit PosedHand(const models::HandModel& hand);

  // Computes DOFs, link poses and virtual contacts for this placement unless
  // they are already current. \note real-time safe.
  void place(const HandPlacement& placement) noexcept;

  const models::HandModel& hand() const { return hand_; }
  std::span<const double> dof_values() const { return dof_values_; }
  std::span<const Pose> X_ObjectLink() const { return X_ObjectLink_; }
  const Pose& X_ObjectHand() const { return X_ObjectHand_; }
  // One per hand.virtual_contacts(): position and outward normal, object frame.
  std::span<const models::SurfacePoint> virtual_contacts() const { return virtual_contacts_; }

 private:
  const models::HandModel& hand_;
  std::vector<double> amplitudes_;
  std::vector<double> dof_values_;
  std::vector<Pose> X_ObjectLink_;
  Pose X_ObjectHand_ = Pose::Identity();
  std::vector<models::SurfacePoint> virtual_contacts_;
  std::uint64_t placed_id_ = 0;
  bool placed_ = false;
};

// DOF values of a searched posture: the amplitudes padded with 0 for the
// hand's eigengrasps that were not searched (HandModel::amplitudes_to_dofs
// wants all of them). False on size mismatch or more than kMaxEigengrasps
// eigengrasps. \note real-time safe.
bool amplitudes_to_dofs(const models::HandModel& hand, std::span<const double> amplitudes,
                        std::span<double> dof_values) noexcept;

// The hand's eigengrasp amplitude limits and approach frame in a search
// space configuration (jump = range / 4, default = the amplitude of the
// eigengrasp origin, 0), as the reference's POSE_EIGEN does.
ApproachSpaceConfig approach_space_for(const models::HandModel& hand,
                                       ApproachSpaceConfig config = {});

}  // namespace planner::search
