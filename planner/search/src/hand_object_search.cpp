#include "planner/search/hand_object_search.hpp"

#include <algorithm>

namespace planner::search {

double approach_distance_m(const models::SignedDistanceField& distance_field,
                           const Pose& X_ObjectHand, const Pose& X_HandApproach,
                           double max_distance_m) {
  const Pose X_ObjectApproach = X_ObjectHand * X_HandApproach;
  const Vector3 origin = X_ObjectApproach.translation();
  const Vector3 direction = X_ObjectApproach.linear().col(2);
  constexpr double kHitDistance_m = 1e-3;
  double travelled_m = 0.0;
  for (int step = 0; step < 64 && travelled_m <= max_distance_m; ++step) {
    const double distance_m = distance_field.distance(origin + travelled_m * direction);
    if (distance_m < kHitDistance_m) {
      return std::max(travelled_m, 0.0);
    }
    travelled_m += distance_m;
  }
  return max_distance_m;
}

Stage1Config HandObjectSearch::with_hand_space(const models::HandModel& hand, Stage1Config config) {
  config.space = approach_space_for(hand, config.space);
  return config;
}

HandObjectSearch::HandObjectSearch(const models::HandModel& hand, const models::ObjectModel& object,
                                   const models::SignedDistanceField& distance_field,
                                   const Pose& X_ObjectReference,
                                   const HandObjectSearchConfig& config)
    : distance_field_(distance_field),
      config_(config),
      posed_hand_(hand),
      world_(std::make_unique<models::CollisionWorld>(
          hand, object,
          models::CollisionWorldOptions{.max_contacts_per_pair = 1,
                                        .check_self_collision = config.check_self_collision,
                                        .include_obstacles = true})),
      legality_(posed_hand_, *world_, distance_field, object, config.check_self_collision),
      energy_(posed_hand_, distance_field, object, config.energy),
      wish_energy_(energy_),
      planner_(with_hand_space(hand, config.stage1), legality_, wish_energy_, X_ObjectReference) {
  retarget(X_ObjectReference);
  planner_.reset(config.stage1.seed);  // clears the candidates: seed again
  offer_seeds(object_distance_m_);
}

void HandObjectSearch::set_posture_wish(std::span<const double> amplitudes,
                                        std::span<const double> scales, std::uint32_t wished_mask,
                                        double weight) noexcept {
  const ApproachSpace& space = planner_.space();
  const std::size_t count = std::min({space.eigengrasp_count(), amplitudes.size(), scales.size()});
  std::array<double, kMaxEigengrasps> clamped{};
  for (std::size_t k = 0; k < count; ++k) {
    const SearchVariable& amplitude = space.variable(k);
    clamped[k] = std::clamp(amplitudes[k], amplitude.min_value, amplitude.max_value);
  }
  wish_energy_.set_wish({clamped.data(), count}, wished_mask, weight, scales.first(count));
}

void HandObjectSearch::offer_seeds(double object_distance_m) noexcept {
  const ApproachSpace& space = planner_.space();
  const std::size_t amplitudes = space.eigengrasp_count();
  // Shape 0 (the wished posture) only while a wish stands.
  const std::size_t first_shape = wish_energy_.has_wish() ? 0 : 1;
  for (const double standoff_m : config_.seed_standoffs_m) {
    for (std::size_t shape = first_shape; shape < 4; ++shape) {
      SearchState state = space.default_state();
      state.values[space.wrist1_index()] = 0.0;
      state.values[space.wrist2_index()] = 0.0;
      const SearchVariable& distance = space.variable(space.distance_index());
      state.values[space.distance_index()] =
          std::clamp(object_distance_m - standoff_m, distance.min_value, distance.max_value);
      for (std::size_t i = 0; i < amplitudes; ++i) {
        const bool at_minimum = (shape == 2 && i > 0) || shape == 3;
        if (shape == 0) {
          if (wish_energy_.wishes(i)) {
            state.values[i] = wish_energy_.wished_amplitude(i);
          }
        } else if (at_minimum) {
          state.values[i] = space.variable(i).min_value;
        }
      }
      planner_.offer_seed(state);
    }
  }
}

void HandObjectSearch::retarget(const Pose& X_ObjectReference, RetargetMode mode) {
  const double distance_m =
      approach_distance_m(distance_field_, X_ObjectReference, planner_.space().X_HandApproach(),
                          config_.max_approach_distance_m);
  planner_.retarget(X_ObjectReference, distance_m, mode);
  object_distance_m_ = distance_m;
  offer_seeds(distance_m);
}

}  // namespace planner::search
