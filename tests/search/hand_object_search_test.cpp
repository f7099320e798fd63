// Stage 1 end to end on the Barrett hand: the wired HandObjectSearch finds
// potential force-closure pre-grasps near the user's approach, offers the
// user's own approach as a candidate at once, runs without
// heap allocation after warm-up (ODE included) and measures the approach
// distance.
#include "planner/search/hand_object_search.hpp"

#include <gtest/gtest.h>

#include <vector>

#include "barrett_scene.hpp"
#include "planner/models/object_set.hpp"
#include "planner/models/ode_thread.hpp"
#include "test_support/allocation_counter.hpp"

namespace planner::search {
namespace {

class BarrettStage1 : public ::testing::Test {
 protected:
  models::OdeThreadScope ode;
  models::HandModel hand = models::load_hand("barrett");
  models::ObjectModel cylinder = models::make_builtin_object("cylinder");  // r 35 mm, 15 cm high
  models::SignedDistanceField field{cylinder.mesh};
  // The user's wrist 12 cm above the top, approaching straight down.
  Pose X_ObjectReference = search_test::hand_facing_down(Vector3(0, 0, 0.15 + 0.12));
};

TEST_F(BarrettStage1, ApproachDistanceIsMeasuredAlongTheApproachDirection) {
  EXPECT_NEAR(approach_distance_m(field, X_ObjectReference, hand.X_HandApproach(), 0.2), 0.12,
              0.003);
  // Pointing beside the object: nothing within the cap.
  const Pose beside = search_test::hand_facing_down(Vector3(0.2, 0, 0.27));
  EXPECT_EQ(approach_distance_m(field, beside, hand.X_HandApproach(), 0.2), 0.2);
}

TEST_F(BarrettStage1, FindsAPotentialForceClosurePreGraspNearTheApproach) {
  HandObjectSearch search(hand, cylinder, field, X_ObjectReference);
  search.planner().step(4000);
  const CandidateBuffer& candidates = search.planner().candidates();
  ASSERT_GT(candidates.size(), 0u);
  EXPECT_LT(candidates[0].energy, 0.0);
  EXPECT_EQ(search.planner().statistics().stuck_episodes, 0u);
  // Every candidate lies inside the cone: its wrist is where the search
  // variables put it relative to the user's reference.
  for (const Candidate& candidate : candidates.candidates()) {
    EXPECT_TRUE(search.planner().space().contains(candidate.state));
    EXPECT_TRUE(
        candidate.X_ObjectHand.isApprox(search.planner().X_ObjectHand(candidate.state), 1e-12));
  }
}

TEST_F(BarrettStage1, TheUsersOwnApproachIsACandidateBeforeAnyStep) {
  HandObjectSearch search(hand, cylinder, field, X_ObjectReference);
  const Stage1Planner& planner = search.planner();
  ASSERT_GT(planner.statistics().seeds_admitted, 0u);
  ASSERT_EQ(planner.candidates().size(), planner.statistics().seeds_admitted);
  const double object_distance_m =
      approach_distance_m(field, X_ObjectReference, hand.X_HandApproach(), 0.2);
  const Vector3 approach_Object = X_ObjectReference.linear() * Vector3::UnitZ();
  for (const Candidate& seed : planner.candidates().candidates()) {
    // Straight along the user's approach, stopped short of the object.
    const Vector3 moved_m = seed.X_ObjectHand.translation() - X_ObjectReference.translation();
    EXPECT_TRUE(seed.X_ObjectHand.linear().isApprox(X_ObjectReference.linear(), 1e-12));
    EXPECT_NEAR(moved_m.cross(approach_Object).norm(), 0.0, 1e-9);
    EXPECT_GT(moved_m.dot(approach_Object), 0.0);
    EXPECT_LT(moved_m.dot(approach_Object), object_distance_m);
  }
  // A re-target seeds again; no seeds configured, none.
  search.planner().clear_candidates();
  search.retarget(X_ObjectReference);
  EXPECT_GT(planner.candidates().size(), 0u);
  HandObjectSearchConfig unseeded;
  unseeded.seed_standoffs_m.clear();
  HandObjectSearch plain(hand, cylinder, field, X_ObjectReference, unseeded);
  EXPECT_EQ(plain.planner().candidates().size(), 0u);
}

TEST_F(BarrettStage1, CandidatePosturesMapToTheDofsTheSearchPlaced) {
  HandObjectSearch search(hand, cylinder, field, X_ObjectReference);
  search.planner().step(1000);
  ASSERT_GT(search.planner().candidates().size(), 0u);
  const Candidate& best = search.planner().candidates()[0];
  std::vector<double> dofs(hand.dof_count());
  ASSERT_TRUE(amplitudes_to_dofs(hand, best.amplitudes(), dofs));
  const HandPlacement placement{1u << 30, best.state, best.amplitudes(), best.X_ObjectHand};
  search.posed_hand().place(placement);
  for (std::size_t i = 0; i < dofs.size(); ++i) {
    EXPECT_DOUBLE_EQ(dofs[i], search.posed_hand().dof_values()[i]);
  }
}

TEST_F(BarrettStage1, StepsAllocateNothingAfterWarmUpOdeIncluded) {
  HandObjectSearch search(hand, cylinder, field, X_ObjectReference);
  search.planner().step(200);
  test_support::AllocationScope scope;
  search.planner().step(3000);
  search.retarget(X_ObjectReference * Pose(Eigen::Translation3d(0.01, 0, 0)));
  search.planner().step(500);
  EXPECT_EQ(scope.allocations(), 0u);
  EXPECT_GT(search.legality().statistics().ode_queries, 100u) << "ODE must have been exercised";
}

TEST_F(BarrettStage1, TheSameSeedGivesTheSameCandidatesOnTheRealEnergy) {
  HandObjectSearch first(hand, cylinder, field, X_ObjectReference);
  HandObjectSearch second(hand, cylinder, field, X_ObjectReference);
  first.planner().step(1500);
  second.planner().step(1500);
  ASSERT_EQ(first.planner().candidates().size(), second.planner().candidates().size());
  for (std::size_t i = 0; i < first.planner().candidates().size(); ++i) {
    EXPECT_EQ(first.planner().candidates()[i].state, second.planner().candidates()[i].state);
  }
}

}  // namespace
}  // namespace planner::search
