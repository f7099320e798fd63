#include "planner/search/posed_hand.hpp"

#include <algorithm>
#include <array>

namespace planner::search {

PosedHand::PosedHand(const models::HandModel& hand)
    : hand_(hand),
      amplitudes_(hand.eigengrasp_count(), 0.0),
      dof_values_(hand.dof_count(), 0.0),
      X_ObjectLink_(hand.link_count(), Pose::Identity()),
      virtual_contacts_(hand.virtual_contacts().size()) {}

void PosedHand::place(const HandPlacement& placement) noexcept {
  if (placed_ && placement.placement_id == placed_id_) {
    return;
  }
  // The model wants every eigengrasp's amplitude; the ones not searched stay 0.
  const std::size_t count = std::min(placement.amplitudes.size(), amplitudes_.size());
  std::copy_n(placement.amplitudes.begin(), count, amplitudes_.begin());
  hand_.amplitudes_to_dofs(amplitudes_, dof_values_);
  X_ObjectHand_ = placement.X_ObjectHand;
  hand_.forward_kinematics(dof_values_, placement.X_ObjectHand, X_ObjectLink_);
  hand_.virtual_contact_points(X_ObjectLink_, virtual_contacts_);
  placed_id_ = placement.placement_id;
  placed_ = true;
}

bool amplitudes_to_dofs(const models::HandModel& hand, std::span<const double> amplitudes,
                        std::span<double> dof_values) noexcept {
  const std::size_t count = hand.eigengrasp_count();
  if (count > kMaxEigengrasps || amplitudes.size() > count) {
    return false;
  }
  std::array<double, kMaxEigengrasps> padded{};
  std::copy(amplitudes.begin(), amplitudes.end(), padded.begin());
  return hand.amplitudes_to_dofs(std::span<const double>(padded.data(), count), dof_values);
}

ApproachSpaceConfig approach_space_for(const models::HandModel& hand, ApproachSpaceConfig config) {
  const auto& eigengrasps = hand.eigengrasps().eigengrasps;
  config.eigengrasp_count = std::clamp<std::size_t>(
      std::min(config.eigengrasp_count, eigengrasps.size()), 1, kMaxEigengrasps);
  for (std::size_t i = 0; i < std::min(eigengrasps.size(), kMaxEigengrasps); ++i) {
    const models::Eigengrasp& eigengrasp = eigengrasps[i];
    if (eigengrasp.max_amplitude > eigengrasp.min_amplitude) {
      const double range = eigengrasp.max_amplitude - eigengrasp.min_amplitude;
      config.amplitudes[i] = {"eigengrasp",
                              eigengrasp.min_amplitude,
                              eigengrasp.max_amplitude,
                              std::clamp(0.0, eigengrasp.min_amplitude, eigengrasp.max_amplitude),
                              range / 4.0,
                              false};
    }
  }
  config.X_HandApproach = hand.X_HandApproach();
  return config;
}

}  // namespace planner::search
