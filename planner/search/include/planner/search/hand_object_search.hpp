// Stage 1 for one hand and one object, wired: a PosedHand shared by the
// HandLegality check (SDF cull + ODE) and the guided potential-quality
// energy, driving a Stage1Planner. This is what the on-line planner owns per
// planning thread.
//
// Thread: construct and use on one thread, inside a models::OdeThreadScope
// that outlives this object (ODE geoms are per thread). Construction
// allocates; step/retarget/candidates do not.
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <span>
#include <vector>

#include "planner/models/collision_world.hpp"
#include "planner/models/hand_model.hpp"
#include "planner/models/object_model.hpp"
#include "planner/models/signed_distance_field.hpp"
#include "planner/search/hand_legality.hpp"
#include "planner/search/posed_hand.hpp"
#include "planner/search/posture_wish_energy.hpp"
#include "planner/search/potential_quality_energy.hpp"
#include "planner/search/stage1_planner.hpp"

namespace planner::search {

struct HandObjectSearchConfig {
  // space.eigengrasp_count, cone and d defaults; the amplitude limits and the
  // approach frame are taken from the hand (approach_space_for).
  Stage1Config stage1;
  PotentialQualityConfig energy;
  bool check_self_collision = true;
  // Object distance along the approach is looked for up to this far
  // (the reference caps it at 200 mm).
  double max_approach_distance_m = 0.200;
  // On every re-target, offer stage 2 the user's own approach at once: the
  // hand straight along it (no tilt), its approach point this far short of
  // the object, in each seed pre-shape (see seed_states). Why: the annealing
  // needs tens of ms to a few hundred to reach a candidate, while pointing
  // the hand at the object is often a grasp already (paper section 2: the
  // user steers; issue #6). Empty: no seeds.
  std::vector<double> seed_standoffs_m = {0.010, 0.030};
};

// Distance from the hand's approach point along its approach direction to
// the object surface (sphere tracing the distance field, at most 64 steps),
// or max_distance_m when the ray misses. \note real-time safe.
double approach_distance_m(const models::SignedDistanceField& distance_field,
                           const Pose& X_ObjectHand, const Pose& X_HandApproach,
                           double max_distance_m);

class HandObjectSearch {
 public:
  // X_ObjectReference: the user's wrist (hand frame) in the object frame.
  // All references must outlive this object.
  HandObjectSearch(const models::HandModel& hand, const models::ObjectModel& object,
                   const models::SignedDistanceField& distance_field, const Pose& X_ObjectReference,
                   const HandObjectSearchConfig& config = {});

  // The user's wrist moved: measures the object distance along the new
  // approach, re-ranges d and re-targets the planner. \note real-time safe.
  void retarget(const Pose& X_ObjectReference, RetargetMode mode = RetargetMode::follow_reference);

  // The user's posture wish (PostureWishEnergy): amplitudes[k] for the bits
  // of wished_mask, in the hand's amplitude units, scales[k] (> 0) the
  // amplitude per unit of the user's channel; weight 0 or mask 0 ends it. While a wish stands,
  // every re-target also seeds the wished posture (before the others). Takes effect from the next
  // step; call retarget() to re-seed at once. \note real-time safe.
  void set_posture_wish(std::span<const double> amplitudes, std::span<const double> scales,
                        std::uint32_t wished_mask, double weight) noexcept;
  const PostureWishEnergy& posture_wish() const { return wish_energy_; }

  Stage1Planner& planner() { return planner_; }
  const Stage1Planner& planner() const { return planner_; }
  PosedHand& posed_hand() { return posed_hand_; }
  HandLegality& legality() { return legality_; }
  PotentialQualityEnergy& energy() { return energy_; }
  models::CollisionWorld& collision_world() { return *world_; }

 private:
  static Stage1Config with_hand_space(const models::HandModel& hand, Stage1Config config);
  // Pre-shapes: with a posture wish, the wished amplitudes first; the eigengrasp origin; the origin
  // with every amplitude but the first at its minimum; every amplitude at its minimum (Barrett:
  // spread 1.13 rad with fingers at 0.79 rad, spread 1.13 open, spread 0 open).
  void offer_seeds(double object_distance_m) noexcept;

  const models::SignedDistanceField& distance_field_;
  HandObjectSearchConfig config_;
  PosedHand posed_hand_;
  std::unique_ptr<models::CollisionWorld> world_;
  HandLegality legality_;
  PotentialQualityEnergy energy_;
  PostureWishEnergy wish_energy_;  // energy_ plus the user's posture wish
  Stage1Planner planner_;
  double object_distance_m_ = 0.0;
};

}  // namespace planner::search
