// Closing + contacts + exact quality for one pre-grasp (see grasp_check.hpp).
#include "planner/closing/grasp_check.hpp"

#include <algorithm>

namespace planner::closing {

GraspCheck::GraspCheck(const models::HandModel& hand, const models::ObjectModel& object,
                       const ClearanceField& clearance, const LinkSurfaceSamples& samples,
                       const GraspCheckConfig& config, const MonotonicClock* clock)
    : config_(config),
      world_(hand, object, models::CollisionWorldOptions{.mesh_links = config.mesh_links}),
      closer_(hand, clearance, samples, world_, config.closing, clock),
      validity_(hand, clearance, config.validity_resolution_m, 200'000, &object.mesh),
      contact_model_(hand, config.contacts),
      evaluator_(config.max_quality_contacts, quality::kDefaultFrictionEdges,
                 quality::kSoftEllipsoidEdges, config.max_facets),
      raw_(config.max_raw_contacts),
      quality_contacts_(config.max_quality_contacts),
      records_(config.max_quality_contacts) {
  frame_.center_m = object.mass.center_of_mass_m;
  frame_.torque_scale_m = object.max_radius_m;
}

const GraspCheckResult& GraspCheck::check(const Pose& X_ObjectHand,
                                          std::span<const double> pregrasp_dofs) noexcept {
  result_ = GraspCheckResult{};
  const ClosingResult& closing = closer_.close(X_ObjectHand, pregrasp_dofs);
  if (closing.status != ClosingStatus::converged) {
    return result_;
  }
  bool truncated = false;
  const std::size_t raw_count =
      world_.contacts(closer_.link_poses(), models::kAllLinks, raw_, &truncated);
  result_.raw_contacts_truncated = truncated;
  const std::span<const models::CollisionContact> raw(raw_.data(), raw_count);
  for (const models::CollisionContact& contact : raw) {
    if (contact.other == models::CollisionContact::Other::object) {
      result_.max_penetration_m = std::max(result_.max_penetration_m, contact.depth_m);
    }
  }
  result_.contact_count =
      contact_model_.convert(raw, closer_.link_poses(), quality_contacts_, records_);
  const std::span<const quality::Contact> contacts(quality_contacts_.data(), result_.contact_count);
  result_.quality = evaluator_.evaluate(contacts, frame_, false);
  result_.force_closure = quality::is_closed(result_.quality);
  result_.accepted = result_.force_closure && result_.quality.epsilon > config_.epsilon_threshold;
  if (result_.accepted) {
    const LinkPenetration deepest = validity_.deepest(
        closer_.link_poses(), config_.max_link_penetration_m - config_.validity_resolution_m);
    result_.validity_checked = true;
    result_.deepest_link_penetration_m = deepest.depth_m;
    result_.deepest_link = deepest.link;
    result_.invalid_posture = deepest.capped || deepest.depth_m + config_.validity_resolution_m >
                                                    config_.max_link_penetration_m;
    result_.accepted = !result_.invalid_posture;
  }
  if (result_.accepted && config_.compute_volume) {
    const quality::QualityResult with_volume = evaluator_.evaluate(contacts, frame_, true);
    if (with_volume.status == quality::QualityStatus::ok) {
      result_.quality.volume = with_volume.volume;
    }
  }
  return result_;
}

}  // namespace planner::closing
