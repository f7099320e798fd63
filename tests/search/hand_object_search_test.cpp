// Stage 1 end to end on the Barrett hand: the wired HandObjectSearch finds
// potential force-closure pre-grasps near the user's approach, offers the
// user's own approach as a candidate at once, runs without
// heap allocation after warm-up (ODE included) and measures the approach
// distance.
#include "planner/search/hand_object_search.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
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

// The Barrett's spread (eigengrasp 0) steered by a wish: the walk's
// candidates gather on the wished side, and the wished posture is seeded.
double mean_spread_amplitude(HandObjectSearch& search) {
  const CandidateBuffer& candidates = search.planner().candidates();
  double sum = 0.0;
  for (const Candidate& candidate : candidates.candidates()) {
    sum += candidate.amplitudes()[0];
  }
  return candidates.size() == 0 ? 0.0 : sum / static_cast<double>(candidates.size());
}

TEST_F(BarrettStage1, APostureWishSeedsTheWishedPostureAndPullsTheWalkTowardIt) {
  const std::array<double, 2> scales{3.14, 2.2};
  // Power (spread 0), no wish, pinch (spread 180 deg); each the mean over
  // six walks (random streams), the same six for every case.
  constexpr int kWalks = 6;
  std::array<double, 3> spreads{};
  for (int side = 0; side < 3; ++side) {
    for (int walk = 0; walk < kWalks; ++walk) {
      HandObjectSearchConfig config;
      config.stage1.seed = 100 + static_cast<std::uint64_t>(walk);
      HandObjectSearch search(hand, cylinder, field, X_ObjectReference, config);
      if (side != 1) {
        const std::array<double, 2> wish{side == 0 ? -1.13 : 2.01, 0.0};
        search.set_posture_wish(wish, scales, 0b01, 2.0);
      }
      search.planner().clear_candidates();
      search.retarget(X_ObjectReference);
      bool wished_seed = false;  // one seed in the wished posture per standoff
      for (const Candidate& seed : search.planner().candidates().candidates()) {
        wished_seed =
            wished_seed || std::abs(seed.amplitudes()[0] - (side == 0 ? -1.13 : 2.01)) < 1e-9;
      }
      EXPECT_EQ(wished_seed, side != 1) << "side " << side;
      search.planner().clear_candidates();
      search.planner().step(4000);
      ASSERT_GT(search.planner().candidates().size(), 0u);
      spreads[static_cast<std::size_t>(side)] += mean_spread_amplitude(search) / kWalks;
    }
  }
  // Measured when it was added: power -0.27, no wish 0.09, pinch 0.26 (the
  // spread's amplitude; the session's selection weighs the wish as well).
  EXPECT_LT(spreads[0], spreads[1] - 0.1) << "power " << spreads[0] << ", none " << spreads[1];
  EXPECT_GT(spreads[2], spreads[1] + 0.1) << "pinch " << spreads[2] << ", none " << spreads[1];
}

}  // namespace
}  // namespace planner::search
