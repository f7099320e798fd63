#include "planner/search/potential_quality_energy.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace planner::search {

namespace {

std::size_t points_per_contact(int friction_edges) {
  quality::Contact probe;
  probe.friction = 1.0;
  return quality::wrench_count(probe, friction_edges);
}

}  // namespace

PotentialQualityEnergy::PotentialQualityEnergy(PosedHand& posed_hand,
                                               const models::SignedDistanceField& distance_field,
                                               const models::ObjectModel& object,
                                               PotentialQualityConfig config)
    : posed_hand_(posed_hand),
      distance_field_(distance_field),
      config_(config),
      sweep_(posed_hand.hand(), distance_field, object, config.sweep),
      wrench_frame_{object.mass.center_of_mass_m,
                    object.max_radius_m > 0 ? object.max_radius_m : 1.0},
      forces_(posed_hand.hand().virtual_contacts().size() *
              points_per_contact(config.friction_edges)),
      wrenches_(config.space == PotentialQualitySpace::wrench_6d ? forces_.size() : 0),
      polytope3_(std::max<std::size_t>(forces_.size(), 4)),
      polytope6_(config.space == PotentialQualitySpace::wrench_6d
                     ? std::max<std::size_t>(forces_.size(), 7)
                     : 7,
                 config.space == PotentialQualitySpace::wrench_6d ? config.max_facets_6d : 0) {
  for (const models::VirtualContact& contact : posed_hand.hand().virtual_contacts()) {
    friction_.push_back(contact.friction);
  }
}

double PotentialQualityEnergy::distance_factor(double distance_m,
                                               double normal_cosine) const noexcept {
  if (normal_cosine < config_.min_normal_cosine ||
      std::abs(distance_m) > config_.falloff_distance_m) {
    return 0.0;
  }
  // |d|: legal hands have their contacts outside or on the surface, so a
  // negative distance is only rounding (or a wrong sign from the field).
  return std::cos(std::numbers::pi * std::min(std::abs(distance_m), config_.falloff_distance_m) /
                  config_.falloff_distance_m) +
         1.0;
}

double PotentialQualityEnergy::energy(const HandPlacement& placement) noexcept {
  posed_hand_.place(placement);
  return evaluate_placed().energy;
}

PotentialQualityBreakdown PotentialQualityEnergy::evaluate_placed() noexcept {
  PotentialQualityBreakdown result;
  const auto contacts = posed_hand_.virtual_contacts();
  const bool six_d = config_.space == PotentialQualitySpace::wrench_6d;
  const std::span<const models::VirtualContact> model_contacts =
      posed_hand_.hand().virtual_contacts();
  const bool sweep_needed =
      config_.obstacle_aware && (sweep_.has_obstacles() || config_.drop_missing_fingers);
  std::span<const SweepStop> stops;
  bool swept = false;
  double contact_sum = 0.0;
  std::size_t points = 0;
  for (std::size_t i = 0; i < contacts.size(); ++i) {
    Vector3 gradient;
    const double distance_m = distance_field_.distance_and_normal(contacts[i].position_m, gradient);
    // Toward the object: against the field's outward gradient (also for a
    // contact slightly inside, where the nearest way out is +gradient).
    const double normal_cosine = -contacts[i].normal.dot(gradient);
    contact_sum += config_.contact_distance_weight_per_m * std::abs(distance_m) +
                   config_.contact_normal_weight * (1.0 - normal_cosine);
    const double factor = distance_factor(distance_m, normal_cosine);
    if (factor <= 0.0) {
      continue;
    }
    if (sweep_needed) {
      // Only states with a contact in range pay for the forecast.
      if (!swept) {
        stops = sweep_.sweep(posed_hand_.dof_values(), posed_hand_.X_ObjectHand());
        swept = true;
      }
      const int dof =
          sweep_.closing_dof_of_link(static_cast<std::size_t>(std::max(model_contacts[i].link, 0)));
      const SweepStop stop = dof >= 0 ? stops[static_cast<std::size_t>(dof)] : SweepStop::object;
      const bool missing = stop == SweepStop::finger || stop == SweepStop::limit;
      if (stop == SweepStop::obstacle || (config_.drop_missing_fingers && missing)) {
        ++result.blocked_contacts;
        contact_sum += config_.blocked_contact_penalty;
        continue;
      }
    }
    if (factor > config_.active_factor) {
      ++result.active_contacts;
    }
    quality::Contact contact;
    contact.position_m = contacts[i].position_m;
    contact.normal = contacts[i].normal;
    contact.type = quality::ContactType::point;
    contact.friction = friction_[i];
    if (six_d) {
      const std::size_t written =
          quality::contact_wrenches(contact, wrench_frame_, config_.friction_edges,
                                    std::span<quality::Wrench>(wrenches_).subspan(points));
      for (std::size_t k = points; k < points + written; ++k) {
        wrenches_[k] *= factor;
      }
      points += written;
    } else {
      const std::size_t written = quality::contact_forces(
          contact, config_.friction_edges, std::span<quality::Force>(forces_).subspan(points));
      for (std::size_t k = points; k < points + written; ++k) {
        forces_[k] *= factor;
      }
      points += written;
    }
  }
  result.contact_energy =
      contacts.empty() ? 0.0 : contact_sum / static_cast<double>(contacts.size());
  result.scaled_points = points;

  if (result.active_contacts >= config_.min_active_contacts) {
    const quality::QualityResult quality =
        six_d ? polytope6_.epsilon(std::span<const quality::Wrench>(wrenches_.data(), points))
              : polytope3_.epsilon(std::span<const quality::Force>(forces_.data(), points));
    if (quality.status == quality::QualityStatus::capacity_exceeded ||
        quality.status == quality::QualityStatus::numerical_failure) {
      ++solver_failures_;
    }
    result.potential_closure = quality::is_closed(quality);
    result.epsilon = result.potential_closure ? quality.epsilon : 0.0;
  }

  if (result.potential_closure) {
    result.energy = -result.epsilon;
  } else {
    result.energy = config_.guided ? result.contact_energy : 1.0;
  }
  last_ = result;
  return result;
}

}  // namespace planner::search
