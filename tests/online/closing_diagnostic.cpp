// Why stage 2 rejects the candidates of one bench approach: stage 1 runs as
// the on-line planner runs it (online_search_config(), from the bench's
// user-holdable start pose) and every candidate it streams is closed once;
// the closings are tallied by whether the palm touched, how many fingers
// touch the object, which DOFs stopped at their limit, and the verdict. Not
// a test: a tool for the issue-6 work.
// usage: closing_diagnostic OBJECT DIRECTION_INDEX [stage1_steps]
#include <cstdio>
#include <cstdlib>
#include <map>
#include <string>

#include "planner/closing/clearance_field.hpp"
#include "planner/closing/grasp_check.hpp"
#include "planner/closing/link_surface_samples.hpp"
#include "planner/models/hand_loader.hpp"
#include "planner/models/object_set.hpp"
#include "planner/models/ode_thread.hpp"
#include "planner/models/signed_distance_field.hpp"
#include "planner/online/online_grasp_planner.hpp"
#include "planner/online/stage2_bench.hpp"
#include "planner/search/hand_object_search.hpp"

int main(int argc, char** argv) {
  using namespace planner;
  if (argc < 3) {
    std::fprintf(stderr, "usage: closing_diagnostic OBJECT DIRECTION_INDEX [stage1_steps]\n");
    return 2;
  }
  const models::OdeThreadScope ode;
  const models::HandModel hand = models::load_hand("barrett");
  const models::ObjectModel object = models::make_builtin_object(argv[1]);
  const std::size_t direction = static_cast<std::size_t>(std::atoi(argv[2]));
  const std::size_t steps = argc > 3 ? static_cast<std::size_t>(std::atoi(argv[3])) : 20000;
  const Vector3 from = online::bench_approach_directions().at(direction);
  const online::UserApproach approach = online::user_approach(hand, object, from);
  const models::SignedDistanceField field(object.mesh);
  const closing::ClearanceField clearance(object, field);
  const closing::GraspCheckConfig config;
  const closing::LinkSurfaceSamples samples(hand, config.closing.sample_spacing_m);
  closing::GraspCheck check(hand, object, clearance, samples, config, nullptr);
  search::HandObjectSearchConfig search_config = online::online_search_config();
  search_config.stage1.seed = 1 + direction;
  search::HandObjectSearch search(hand, object, field, approach.X_ObjectWrist, search_config);
  std::map<std::string, int> tally;
  std::vector<double> dofs(hand.dof_count());
  std::size_t closings = 0;
  int verbose = argc > 4 ? std::atoi(argv[4]) : 0;
  for (std::size_t done = 0; done < steps; done += 25) {
    search.planner().step(25);
    for (const search::Candidate& found : search.planner().candidates().candidates()) {
      if (!search::amplitudes_to_dofs(hand, found.amplitudes(), dofs)) {
        continue;
      }
      const closing::GraspCheckResult& checked = check.check(found.X_ObjectHand, dofs);
      const closing::ClosingResult& closed = check.closing();
      ++closings;
      int fingers_on_object = 0;
      std::string limits;
      for (std::size_t d = 0; d < hand.dof_count(); ++d) {
        if (closed.stop[d] == closing::DofStop::limit) {
          limits += std::to_string(d);
        }
      }
      std::uint64_t links = 0;
      for (const closing::ContactRecord& contact : check.contacts()) {
        links |= std::uint64_t{1} << contact.link;
      }
      for (std::uint64_t l = links; l != 0; l &= l - 1) {
        ++fingers_on_object;
      }
      char key[160];
      std::snprintf(key, sizeof key, "%s palm %d links %d limit[%s] contacts %zu",
                    checked.accepted ? "ACCEPT" : (checked.force_closure ? "below " : "no_fc "),
                    closed.palm_touched ? 1 : 0, fingers_on_object, limits.c_str(),
                    std::min<std::size_t>(checked.contact_count, 9));
      ++tally[key];
      if (verbose > 0 && !checked.force_closure && checked.contact_count >= 3) {
        --verbose;
        std::printf("%s eps %.4f palm moved %.1f mm dofs", key, checked.quality.epsilon,
                    1000.0 * closed.approach_moved_m);
        for (std::size_t d = 0; d < hand.dof_count(); ++d) {
          std::printf(" %.2f", closed.dofs[d]);
        }
        std::printf("\n");
        for (const closing::ContactRecord& c : check.contacts()) {
          std::printf("   link %-14s p (%6.1f %6.1f %6.1f) mm n (%5.2f %5.2f %5.2f) mu %.2f%s\n",
                      hand.links()[static_cast<std::size_t>(c.link)].name.c_str(),
                      1000 * c.position_m.x(), 1000 * c.position_m.y(), 1000 * c.position_m.z(),
                      c.normal.x(), c.normal.y(), c.normal.z(), c.friction, c.soft ? " soft" : "");
        }
      }
    }
    search.planner().clear_candidates();
  }
  std::printf("%s direction %zu (%.0f deg, %.0f cm): %zu closings\n", argv[1], direction,
              approach.elevation_deg, 100.0 * approach.distance_m, closings);
  for (const auto& [key, count] : tally) {
    std::printf("%5d %s\n", count, key.c_str());
  }
  return 0;
}
