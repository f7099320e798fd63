// Where a link ends up inside a thin part: closes the Barrett from random
// approaches (random aim offset, roll, spread and standoff) on each thin-part
// solid and measures, with the analytic oracle (tests/support
// thin_part_solids.hpp), how deep the link volumes reach at the start
// posture, after the approach and at the end, against the depth ODE reports.
// Not a test: the tool behind the root-cause table of issue 15.
//
// usage: thin_part_diagnostic [trials_per_solid] [seed]
#include <cstdio>
#include <cstdlib>
#include <random>

#include "planner/closing/clearance_field.hpp"
#include "planner/closing/grasp_check.hpp"
#include "planner/closing/link_surface_samples.hpp"
#include "planner/models/hand_loader.hpp"
#include "planner/models/ode_thread.hpp"
#include "planner/models/signed_distance_field.hpp"
#include "thin_part_solids.hpp"

namespace {

using planner::Matrix3;
using planner::Pose;
using planner::Vector3;

Vector3 random_unit(std::mt19937_64& random) {
  std::normal_distribution<double> normal;
  Vector3 v(normal(random), normal(random), normal(random));
  return v.normalized();
}

}  // namespace

int main(int argc, char** argv) {
  const int trials = argc > 1 ? std::atoi(argv[1]) : 200;
  const unsigned seed = argc > 2 ? static_cast<unsigned>(std::atoi(argv[2])) : 1u;
  planner::models::OdeThreadScope ode;
  const planner::models::HandModel hand = planner::models::load_hand("barrett");
  std::printf("%-12s %6s %6s %6s %6s %6s %8s %8s\n", "solid", "closed", "start", "final", "accept",
              "acc>1mm", "worst_mm", "ode_mm");
  for (const thin_part::Solid& solid : thin_part::standard_solids()) {
    const planner::models::ObjectModel object =
        planner::models::make_object(solid.name, solid.mesh());
    const planner::models::SignedDistanceField exact(object.mesh);
    const planner::closing::ClearanceField field(object, exact);
    planner::closing::GraspCheckConfig config;
    const planner::closing::LinkSurfaceSamples samples(hand, config.closing.sample_spacing_m);
    planner::closing::GraspCheck check(hand, object, field, samples, config, nullptr);
    std::mt19937_64 random(seed);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    std::vector<Pose> X_ObjectLink(hand.link_count());
    std::vector<double> dofs(hand.dof_count());
    int closed = 0, start_bad = 0, final_bad = 0, accepted = 0, accepted_bad = 0;
    double worst_mm = 0.0, ode_at_worst_mm = 0.0;
    for (int trial = 0; trial < trials; ++trial) {
      const Vector3 from = random_unit(random);
      const Vector3 aim = object.mass.center_of_mass_m + 0.3 * object.max_radius_m *
                                                             (unit(random) - 0.5) * 2.0 *
                                                             random_unit(random);
      Vector3 x = random_unit(random).cross(from).normalized();
      Pose X_ObjectApproach = Pose::Identity();
      Matrix3 R;
      R.col(2) = -from;
      R.col(0) = x;
      R.col(1) = R.col(2).cross(x);
      X_ObjectApproach.linear() = R;
      for (std::size_t d = 0; d < hand.dof_count(); ++d) {
        const auto& dof = hand.dofs()[d];
        dofs[d] = dof.closing_velocity_per_s == 0.0
                      ? dof.lower + unit(random) * (dof.upper - dof.lower)
                      : dof.lower + 0.3 * unit(random) * (dof.upper - dof.lower);
      }
      // Walk in from far until the hand would touch, then back off 0-25 mm.
      double t = object.max_radius_m + 0.25;
      bool found = false;
      for (; t > -0.05; t -= 0.002) {
        X_ObjectApproach.translation() = aim + t * from;
        const Pose X_ObjectHand = X_ObjectApproach * hand.X_HandApproach().inverse();
        hand.forward_kinematics(dofs, X_ObjectHand, X_ObjectLink);
        if (check.world().hand_collides(X_ObjectLink)) {
          found = true;
          break;
        }
      }
      if (!found)
        continue;
      t += 0.004 + 0.025 * unit(random);
      X_ObjectApproach.translation() = aim + t * from;
      const Pose X_ObjectHand = X_ObjectApproach * hand.X_HandApproach().inverse();
      hand.forward_kinematics(dofs, X_ObjectHand, X_ObjectLink);
      const double start_mm =
          1e3 * thin_part::deepest_link_point(hand, X_ObjectLink, solid, 0.001).depth_m;
      if (start_mm > 1.0)
        ++start_bad;
      const auto& result = check.check(X_ObjectHand, dofs);
      if (check.closing().status != planner::closing::ClosingStatus::converged)
        continue;
      ++closed;
      const thin_part::Penetration end =
          thin_part::deepest_link_point(hand, check.link_poses(), solid, 0.001);
      const double end_mm = 1e3 * end.depth_m;
      if (end_mm > 1.0)
        ++final_bad;
      if (result.accepted) {
        ++accepted;
        if (end_mm > 1.0)
          ++accepted_bad;
      }
      if (end_mm > worst_mm) {
        worst_mm = end_mm;
        ode_at_worst_mm = 1e3 * result.max_penetration_m;
        if (std::getenv("THIN_VERBOSE") != nullptr) {
          std::printf(
              "  trial %d: link %s %.2f mm (ODE %.3f), start %.2f, approach moved %.1f mm, "
              "palm %d, steps %zu\n",
              trial, hand.links()[static_cast<std::size_t>(end.link)].name.c_str(), end_mm,
              ode_at_worst_mm, start_mm, 1e3 * check.closing().approach_moved_m,
              check.closing().palm_touched ? 1 : 0, check.closing().steps);
        }
      }
    }
    std::printf("%-12s %6d %6d %6d %6d %6d %8.2f %8.3f\n", solid.name.c_str(), closed, start_bad,
                final_bad, accepted, accepted_bad, worst_mm, ode_at_worst_mm);
  }
  return 0;
}
