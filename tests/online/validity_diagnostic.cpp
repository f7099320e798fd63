// Which grasps the planner's validity check rejects on the built-in objects,
// and what an independent method says of them: closes the bench's stage-1
// candidates (collect_pregrasps) with GraspCheck and, for every grasp the
// check marks invalid_posture, prints the deepest link by PostureValidity,
// the containment depth against the object mesh alone (ray parity) and the
// obstacles' analytic depth. Not a test: the issue-15 tool that tells a
// real penetration from a false alarm.
//
// usage: validity_diagnostic [candidates_per_object]
#include <cstdio>
#include <cstdlib>
#include <vector>

#include "planner/closing/clearance_field.hpp"
#include "planner/closing/grasp_check.hpp"
#include "planner/closing/link_surface_samples.hpp"
#include "planner/models/hand_loader.hpp"
#include "planner/models/link_volume_points.hpp"
#include "planner/models/mesh_containment.hpp"
#include "planner/models/object_set.hpp"
#include "planner/models/obstacle_distance_field.hpp"
#include "planner/models/ode_thread.hpp"
#include "planner/online/stage2_bench.hpp"
#include "planner/online/user_success_bench.hpp"

int main(int argc, char** argv) {
  planner::online::Stage2BenchOptions options;
  options.candidates_per_object = argc > 1 ? static_cast<std::size_t>(std::atoi(argv[1])) : 48;
  const planner::models::OdeThreadScope ode;
  const planner::models::HandModel hand = planner::models::load_hand("barrett");
  const planner::closing::GraspCheckConfig config;
  const planner::closing::LinkSurfaceSamples samples(hand, config.closing.sample_spacing_m);
  std::size_t checked = 0, invalid = 0, confirmed = 0;
  for (const auto& info : planner::models::builtin_objects()) {
    const planner::models::ObjectModel object = planner::models::make_builtin_object(info.name);
    const planner::models::SignedDistanceField field(object.mesh);
    const planner::closing::ClearanceField clearance(object, field);
    const planner::models::MeshContainment containment(object.mesh);
    const planner::models::ObstacleDistanceField obstacles(object.obstacles);
    planner::closing::GraspCheck check(hand, object, clearance, samples, config, nullptr);
    for (const auto& pregrasp : planner::online::collect_pregrasps(hand, object, field, options)) {
      const auto& result = check.check(pregrasp.X_ObjectHand, pregrasp.dofs_rad);
      checked += result.validity_checked ? 1 : 0;
      if (!result.invalid_posture)
        continue;
      ++invalid;
      const auto mesh_depth = planner::online::deepest_link_sample_inside(hand, check.link_poses(),
                                                                          containment, 0.0005, 1.0);
      double obstacle_depth = 0.0;
      int obstacle_link = -1;
      planner::models::for_each_link_volume_point(
          hand, check.link_poses(), 0.0005, [](const planner::Pose&, double) { return true; },
          [&](int link, const planner::Vector3& p) {
            const double d = -obstacles.signed_distance(p);
            if (d > obstacle_depth) {
              obstacle_depth = d;
              obstacle_link = link;
            }
          });
      if (std::getenv("VALIDITY_DEBUG") != nullptr) {
        std::vector<planner::models::CollisionContact> contacts(64);
        const std::size_t n =
            check.world().contacts(check.link_poses(), planner::models::kAllLinks, contacts);
        for (std::size_t c = 0; c < n; ++c) {
          if (contacts[c].other == planner::models::CollisionContact::Other::obstacle) {
            std::printf("   ODE obstacle contact: %s depth %.2f mm\n",
                        hand.links()[static_cast<std::size_t>(contacts[c].link)].name.c_str(),
                        1e3 * contacts[c].depth_m);
          }
        }
        std::vector<planner::Pose> start(hand.link_count());
        hand.forward_kinematics(pregrasp.dofs_rad, pregrasp.X_ObjectHand, start);
        double start_depth = 0.0;
        planner::models::for_each_link_volume_point(
            hand, start, 0.001, [](const planner::Pose&, double) { return true; },
            [&](int, const planner::Vector3& p) {
              start_depth = std::max(start_depth, -obstacles.signed_distance(p));
            });
        std::vector<planner::models::CollisionContact> start_contacts(64);
        const std::size_t sn =
            check.world().contacts(start, planner::models::kAllLinks, start_contacts);
        std::printf("   start: hand_collides %d, contacts %zu (first depth %.2f mm)\n",
                    check.world().hand_collides(start) ? 1 : 0, sn,
                    sn > 0 ? 1e3 * start_contacts[0].depth_m : 0.0);
        const auto& closing = check.closing();
        std::printf(
            "   start obstacle depth %.2f mm, approach moved %.1f mm palm %d steps %zu dofs",
            1e3 * start_depth, 1e3 * closing.approach_moved_m, closing.palm_touched ? 1 : 0,
            closing.steps);
        for (std::size_t d = 0; d < hand.dof_count(); ++d)
          std::printf(" %.3f/%d", closing.dofs[d], static_cast<int>(closing.stop[d]));
        std::printf("\n");
      }
      confirmed += std::max(mesh_depth.depth_m, obstacle_depth) > 1e-3 ? 1 : 0;
      std::printf(
          "%-9s validity %s %.2f mm | mesh (containment) %s %.2f mm | obstacles %s %.2f mm\n",
          info.name.c_str(),
          hand.links()[static_cast<std::size_t>(result.deepest_link)].name.c_str(),
          1e3 * result.deepest_link_penetration_m,
          mesh_depth.link >= 0
              ? hand.links()[static_cast<std::size_t>(mesh_depth.link)].name.c_str()
              : "-",
          1e3 * mesh_depth.depth_m,
          obstacle_link >= 0 ? hand.links()[static_cast<std::size_t>(obstacle_link)].name.c_str()
                             : "-",
          1e3 * obstacle_depth);
    }
  }
  std::printf(
      "validity checked %zu grasps, rejected %zu, of which %zu confirmed > 1 mm by the "
      "independent methods\n",
      checked, invalid, confirmed);
  return 0;
}
