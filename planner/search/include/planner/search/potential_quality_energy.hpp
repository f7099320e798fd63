// The stage-1 energy: the reference's GUIDED_POTENTIAL_QUALITY
// (../shared/reference/graspit-planner.md §3; paper §2.1). Lower is better.
//
// For each virtual contact i (position p_i, outward normal n_i = the direction
// the finger would push, object frame) the signed-distance field gives its
// distance d_i (m, negative inside) and the direction u_i toward the object
// (minus the field's gradient). With cos_i = n_i . u_i:
//
//   distance factor  f_i = cos(pi * |d_i| / D) + 1   if |d_i| <= D and cos_i >= C_min,
//                    f_i = 0                               otherwise,
//   so f = 2 in contact, 1 at D/2 and 0 at D (D = 50 mm, C_min = 0.7 ~ 45.6 deg);
//   contact i is "active" when f_i > 0.25 (d < ~38.5 mm).
//
//   potential quality: the friction-cone edges of every contact with f_i > 0
//   (point contacts, the model's friction, 8 edges), each scaled by f_i, in
//   the 3-D force space (default) or the 6-D wrench space about the object's
//   centre of mass with torques divided by its max radius; eps = the
//   Ferrari-Canny epsilon of their convex hull (planner/quality's exact
//   expanding-polytope solver). E_pq = -eps with >= 3 active contacts and the
//   origin strictly inside the hull; otherwise there is no potential closure.
//   eps is in units of (unit normal force) x f, so -eps lies in about [-2, 0).
//
//   contact energy: E_c = mean_i (1000 * |d_i| + 50 * (1 - cos_i)), |d| in mm:
//   always >= 0, 0 only with every contact on the surface facing it.
//
//   guided energy (default): E = E_pq when there is potential closure, else
//   E_c. Negative means "potentially force closure"; positive values guide
//   the search toward the object.
//
//   closing forecast (this project's addition, on by default): when some
//   contact has f_i > 0, a FingerSweep forecasts the closing; the contacts
//   on a finger it sees reaching into an obstacle before the object (or, with
//   drop_missing_fingers, jamming into another finger or closing to its limit
//   without touching the object) count as f_i = 0, and each adds
//   blocked_contact_penalty to the sum behind E_c, as if it were that far off
//   in mm. Such fingers stop on the table, or off the object, in stage 2, so
//   their contacts never form.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "planner/models/object_model.hpp"
#include "planner/models/signed_distance_field.hpp"
#include "planner/quality/contact.hpp"
#include "planner/quality/expanding_polytope.hpp"
#include "planner/search/finger_sweep.hpp"
#include "planner/search/posed_hand.hpp"
#include "planner/search/state_evaluation.hpp"

namespace planner::search {

enum class PotentialQualitySpace { force_3d, wrench_6d };

struct PotentialQualityConfig {
  PotentialQualitySpace space = PotentialQualitySpace::force_3d;
  double falloff_distance_m = 0.050;  // D: the factor reaches 0 here
  double min_normal_cosine = 0.7;     // C_min
  double active_factor = 0.25;        // f above this counts as active
  std::size_t min_active_contacts = 3;
  int friction_edges = quality::kDefaultFrictionEdges;
  // false: the pure potential quality (+1 when there is no potential closure,
  // the reference's POTENTIAL_QUALITY_ENERGY).
  bool guided = true;
  double contact_distance_weight_per_m = 1000.0;  // |d| in mm
  double contact_normal_weight = 50.0;
  // Facet pool of the 6-D solver (~250 bytes each); a state needing more
  // reports no potential closure (counted in statistics). Unused in 3-D.
  std::size_t max_facets_6d = 50000;
  // See "closing forecast" above; false: the reference's energy, blind to
  // obstacles and to how the fingers close.
  bool obstacle_aware = true;
  double blocked_contact_penalty = 50.0;
  // Also drop fingers forecast to miss the object. Why: pre-grasps with the
  // fingers nearly closed and the object off to one side scored as potential
  // closure, then jammed the fingers together in stage 2 (14% of the
  // closings, 7% of them force closure).
  bool drop_missing_fingers = true;
  FingerSweepConfig sweep;
};

// Everything one evaluation computed, for tests and diagnostics.
struct PotentialQualityBreakdown {
  double energy = 0.0;
  double contact_energy = 0.0;
  double epsilon = 0.0;
  bool potential_closure = false;
  std::size_t active_contacts = 0;
  std::size_t scaled_points = 0;
  std::size_t blocked_contacts = 0;  // dropped by the closing forecast
};

class PotentialQualityEnergy final : public SearchEnergy {
 public:
  PotentialQualityEnergy(PosedHand& posed_hand, const models::SignedDistanceField& distance_field,
                         const models::ObjectModel& object, PotentialQualityConfig config = {});

  double energy(const HandPlacement& placement) noexcept override;

  // The same for the hand as last placed (PosedHand::place already called).
  PotentialQualityBreakdown evaluate_placed() noexcept;

  // f(d, cos) as documented above.
  double distance_factor(double distance_m, double normal_cosine) const noexcept;

  const PotentialQualityConfig& config() const { return config_; }
  const PotentialQualityBreakdown& last() const { return last_; }
  // Epsilon calls that ran out of the solver's fixed memory or failed numerically.
  std::uint64_t solver_failures() const { return solver_failures_; }

 private:
  PosedHand& posed_hand_;
  const models::SignedDistanceField& distance_field_;
  PotentialQualityConfig config_;
  FingerSweep sweep_;
  quality::WrenchFrame wrench_frame_;
  std::vector<double> friction_;  // per virtual contact
  std::vector<quality::Force> forces_;
  std::vector<quality::Wrench> wrenches_;
  quality::ExpandingPolytope<3> polytope3_;
  quality::ExpandingPolytope<6> polytope6_;
  PotentialQualityBreakdown last_;
  std::uint64_t solver_failures_ = 0;
};

}  // namespace planner::search
