// Views of the configuration in the fixed-size forms the RT objects take.
#include "firmware/controller_config.hpp"

#include <algorithm>

namespace firmware {

EnvelopeLimits ControllerConfig::envelope_limits() const noexcept {
  EnvelopeLimits limits;
  limits.dof_count = static_cast<std::uint32_t>(std::min(dofs.size(), kMaxHandDofs));
  for (std::size_t dof = 0; dof < limits.dof_count; ++dof) {
    limits.dofs[dof] = dofs[dof].limits;
  }
  limits.max_close_torque_nm = max_close_torque_nm;
  return limits;
}

InteractionParams ControllerConfig::interaction_params() const noexcept {
  InteractionParams params = interaction;
  params.dof_count = static_cast<std::uint32_t>(std::min(dofs.size(), kMaxHandDofs));
  for (std::size_t dof = 0; dof < params.dof_count; ++dof) {
    params.open_posture_rad[dof] = dofs[dof].open_rad;
    params.opens_with_distance[dof] = dofs[dof].opens_with_distance;
    params.selection.min_rad[dof] = dofs[dof].limits.min_rad;
    params.selection.max_rad[dof] = dofs[dof].limits.max_rad;
  }
  params.close_torque_nm = close_torque_nm;
  params.selection.wish_weight = posture_channel.selection_weight;
  return params;
}

namespace {

std::string order_of(std::span<const std::string_view> names) {
  std::string listed = "[";
  for (std::size_t index = 0; index < names.size(); ++index) {
    listed += (index == 0 ? "" : ", ") + std::string(names[index]);
  }
  return listed + "]";
}

}  // namespace

std::string ControllerConfig::dof_order_error(std::string_view whose,
                                              std::span<const std::string_view> names) const {
  const bool same =
      std::equal(dofs.begin(), dofs.end(), names.begin(), names.end(),
                 [](const DofConfig& dof, std::string_view name) { return dof.name == name; });
  if (same) {
    return {};
  }
  std::vector<std::string_view> configured;
  for (const DofConfig& dof : dofs) {
    configured.push_back(dof.name);
  }
  return "key 'hand.dofs': the configuration lists " + order_of(configured) + ", " +
         std::string(whose) + " has " + order_of(names) + " (same names in the same order needed)";
}

}  // namespace firmware
