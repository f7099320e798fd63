// Every solution the on-line planner (deterministic mode: stage 1 + the real
// closing tester) accepts on the thin-part solids, from random user-like
// wrist poses, measured against the analytic oracle
// (tests/support/thin_part_solids.hpp): the closed posture rebuilt with its
// breakaway values, and, to show what an outside tool sees without them, the
// same DOFs rebuilt as if no finger had broken away. Not a test: the tool
// behind the issue-15 root-cause table.
//
// usage: thin_part_planner_diagnostic [runs_per_solid] [slices] [seed]
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <vector>

#include "planner/models/hand_loader.hpp"
#include "planner/models/ode_thread.hpp"
#include "planner/online/online_grasp_planner.hpp"
#include "planner/online/stage2_bench.hpp"
#include "thin_part_solids.hpp"

namespace {

using planner::Pose;
using planner::Vector3;

class FixedClock final : public planner::MonotonicClock {
 public:
  std::int64_t now_ns() const noexcept override { return 1'000'000'000; }
};

Vector3 random_unit(std::mt19937_64& random) {
  std::normal_distribution<double> normal;
  return Vector3(normal(random), normal(random), normal(random)).normalized();
}

}  // namespace

int main(int argc, char** argv) {
  const int runs = argc > 1 ? std::atoi(argv[1]) : 10;
  const int slices = argc > 2 ? std::atoi(argv[2]) : 10;
  const unsigned seed = argc > 3 ? static_cast<unsigned>(std::atoi(argv[3])) : 1u;
  const planner::models::OdeThreadScope ode;
  const planner::models::HandModel hand = planner::models::load_hand("barrett");
  const FixedClock clock;
  std::printf("%-12s %5s %7s %7s %9s %9s %9s %8s\n", "solid", "runs", "solved", "sols", "bad>1mm",
              "worst_mm", "nobrk>1mm", "invalid");
  for (const thin_part::Solid& solid : thin_part::standard_solids()) {
    const planner::models::ObjectModel object =
        planner::models::make_object(solid.name, solid.mesh());
    std::mt19937_64 random(seed);
    int solved = 0, solutions = 0, bad = 0, bad_without_breakaway = 0;
    std::uint64_t invalid = 0;
    double worst_mm = 0.0;
    for (int run = 0; run < runs; ++run) {
      const Vector3 from = random_unit(random);
      planner::LatestValueBox<planner::online::HandPoseInput> hand_box;
      planner::LatestValueBox<planner::online::SolutionSnapshot> snapshot_box;
      planner::online::OnlineGraspPlannerConfig config;
      config.seed = seed * 1000 + static_cast<unsigned>(run);
      const planner::online::UserApproach approach =
          planner::online::user_approach(hand, object, from);
      planner::online::OnlineGraspPlanner planner(hand, object, config, clock, hand_box,
                                                  snapshot_box, approach.X_ObjectWrist);
      for (int s = 0; s < slices; ++s)
        planner.run_deterministic_slice();
      const auto& pipeline = planner.pipeline();
      invalid += pipeline.counters().stage2_invalid_posture;
      solved += pipeline.solution_count() > 0 ? 1 : 0;
      std::vector<double> joints(hand.joint_count());
      std::vector<Pose> X_ObjectLink(hand.link_count());
      for (std::size_t i = 0; i < pipeline.solution_count(); ++i) {
        const planner::online::TestedGrasp& grasp = pipeline.solution(i);
        ++solutions;
        const std::size_t n = grasp.solution.dof_count;
        const std::span<const double> dofs(grasp.solution.closed_dofs_rad.data(), n);
        const Pose X_ObjectHand = planner::from_row_major(grasp.solution.X_ObjectHand);
        hand.dofs_to_joints(dofs, std::span<const double>(grasp.breakaway_at.data(), n), joints);
        hand.forward_kinematics_joints(joints, X_ObjectHand, X_ObjectLink);
        const thin_part::Penetration with =
            thin_part::deepest_link_point(hand, X_ObjectLink, solid, 0.0005);
        hand.forward_kinematics(dofs, X_ObjectHand, X_ObjectLink);
        const thin_part::Penetration without =
            thin_part::deepest_link_point(hand, X_ObjectLink, solid, 0.001);
        bad += with.depth_m > 1e-3 ? 1 : 0;
        bad_without_breakaway += without.depth_m > 1e-3 ? 1 : 0;
        worst_mm = std::max(worst_mm, 1e3 * with.depth_m);
        if (with.depth_m > 1e-3 && std::getenv("THIN_VERBOSE") != nullptr) {
          std::printf("  run %d sol %zu: %s %.2f mm, eps %.3f\n", run, i,
                      hand.links()[static_cast<std::size_t>(with.link)].name.c_str(),
                      1e3 * with.depth_m, grasp.solution.epsilon);
        }
      }
    }
    std::printf("%-12s %5d %7d %7d %9d %9.2f %9d %8llu\n", solid.name.c_str(), runs, solved,
                solutions, bad, worst_mm, bad_without_breakaway,
                static_cast<unsigned long long>(invalid));
  }
  return 0;
}
