// Every solution the on-line planner accepts on thin-part solids (rings of
// 10-20 mm tube radius, plates 10-30 mm thick, an L-plate, a thin-walled
// cup), from random user-like approaches, checked by a method that shares no
// code with the planner: the analytic depth of the solid sampled on a dense
// grid through every link's volume, at the posture rebuilt from the
// solution's closed DOFs and breakaway values. Also: the planner's own
// validity check ran on each of them.
#include <gtest/gtest.h>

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

constexpr double kMaxDepth_m = 1e-3;

TEST(ThinPartSolutions, NoAcceptedGraspHasALinkMoreThanAMillimetreInsideTheSolid) {
  const planner::models::OdeThreadScope ode;
  const planner::models::HandModel hand = planner::models::load_hand("barrett");
  const FixedClock clock;
  std::size_t solutions = 0;
  std::size_t solids_solved = 0;
  for (const thin_part::Solid& solid : thin_part::standard_solids()) {
    const planner::models::ObjectModel object =
        planner::models::make_object(solid.name, solid.mesh());
    std::mt19937_64 random(2026);
    std::normal_distribution<double> normal;
    std::size_t solid_solutions = 0;
    for (int run = 0; run < 3; ++run) {
      const Vector3 from = Vector3(normal(random), normal(random), normal(random)).normalized();
      planner::LatestValueBox<planner::online::HandPoseInput> hand_box;
      planner::LatestValueBox<planner::online::SolutionSnapshot> snapshot_box;
      planner::online::OnlineGraspPlannerConfig config;
      config.seed = 100 + static_cast<std::uint64_t>(run);
      const planner::online::UserApproach approach =
          planner::online::user_approach(hand, object, from);
      planner::online::OnlineGraspPlanner planner(hand, object, config, clock, hand_box,
                                                  snapshot_box, approach.X_ObjectWrist);
      for (int slice = 0; slice < 6; ++slice) {
        planner.run_deterministic_slice();
      }
      const planner::online::OnlinePlanner& pipeline = planner.pipeline();
      std::vector<double> joints(hand.joint_count());
      std::vector<Pose> X_ObjectLink(hand.link_count());
      for (std::size_t i = 0; i < pipeline.solution_count(); ++i) {
        const planner::online::TestedGrasp& grasp = pipeline.solution(i);
        const std::size_t n = grasp.solution.dof_count;
        ASSERT_TRUE(
            hand.dofs_to_joints(std::span<const double>(grasp.solution.closed_dofs_rad.data(), n),
                                std::span<const double>(grasp.breakaway_at.data(), n), joints));
        ASSERT_TRUE(hand.forward_kinematics_joints(
            joints, planner::from_row_major(grasp.solution.X_ObjectHand), X_ObjectLink));
        const thin_part::Penetration oracle =
            thin_part::deepest_link_point(hand, X_ObjectLink, solid, 0.0005);
        EXPECT_LE(oracle.depth_m, kMaxDepth_m)
            << solid.name << " run " << run << " solution " << i << ": link "
            << hand.links()[static_cast<std::size_t>(oracle.link)].name;
        EXPECT_LE(grasp.deepest_link_penetration_m, kMaxDepth_m);
        ++solid_solutions;
      }
    }
    solutions += solid_solutions;
    solids_solved += solid_solutions > 0 ? 1 : 0;
  }
  // Not vacuous: the planner does grasp these solids.
  EXPECT_GE(solids_solved, thin_part::standard_solids().size() - 1);
  EXPECT_GT(solutions, 40u);
}

}  // namespace
