// Stage-1 annealing behaviour on synthetic energies and legality: finds a
// bowl's minimum, is deterministic per seed, escapes or reports illegal
// starts in bounded time, re-targets rigidly and allocates nothing per step.
#include "planner/search/stage1_planner.hpp"

#include <gtest/gtest.h>

#include <chrono>

#include "synthetic_evaluation.hpp"
#include "test_support/allocation_counter.hpp"

namespace planner::search {
namespace {

using search_test::AlwaysLegal;
using search_test::BowlEnergy;
using search_test::IllegalBall;

SearchState bowl_centre(const ApproachSpace& space) {
  SearchState centre = space.default_state();
  centre.values[0] = 1.5;
  centre.values[1] = -2.0;
  centre.values[space.distance_index()] = 0.12;
  centre.values[space.wrist1_index()] = 0.3;
  centre.values[space.wrist2_index()] = -0.4;
  return centre;
}

Pose some_reference() {
  Pose X_ObjectReference(Eigen::AngleAxisd(0.7, Vector3(1, 2, 3).normalized()));
  X_ObjectReference.translation() = Vector3(0.1, -0.2, 0.3);
  return X_ObjectReference;
}

// A bowl scaled like the contact energy (mm: hundreds of units across the
// space), with its minimum at -1.
struct BowlFixture {
  explicit BowlFixture(Stage1Config planner_config = {})
      : config(planner_config),
        space(config.space),
        energy(space, bowl_centre(space), 1000.0, -1.0),
        planner(config, legal, energy, some_reference()) {}

  Stage1Config config;
  ApproachSpace space;
  AlwaysLegal legal;
  BowlEnergy energy;
  Stage1Planner planner;
};

TEST(Stage1Planner, FindsTheMinimumOfAQuadraticBowl) {
  BowlFixture bowl;
  bowl.planner.step(4000);
  ASSERT_GT(bowl.planner.candidates().size(), 0u);
  const Candidate& best = bowl.planner.candidates()[0];
  // The start (the default state) is 0.25 of the space away, energy +250.
  EXPECT_LT(best.energy, -0.5);
  EXPECT_LT(bowl.space.distance(best.state, bowl_centre(bowl.space)), 0.03);
  EXPECT_EQ(bowl.planner.statistics().failed_steps, 0u);
}

TEST(Stage1Planner, CandidatesCarryTheirObjectRelativeWristPose) {
  BowlFixture bowl;
  bowl.planner.step(1000);
  for (const Candidate& candidate : bowl.planner.candidates().candidates()) {
    EXPECT_TRUE(candidate.X_ObjectHand.isApprox(bowl.planner.X_ObjectHand(candidate.state), 1e-12));
    EXPECT_EQ(candidate.amplitudes().size(), 2u);
  }
}

TEST(Stage1Planner, StatesStayInsideTheSearchSpace) {
  Stage1Config config;
  config.space.round_cone = true;
  BowlFixture bowl(config);
  for (int i = 0; i < 3000; ++i) {
    bowl.planner.step();
    ASSERT_TRUE(bowl.space.contains(bowl.planner.current_state())) << "step " << i;
  }
}

TEST(Stage1Planner, SameSeedGivesTheSameCandidates) {
  BowlFixture first;
  BowlFixture second;
  first.planner.step(2500);
  second.planner.step(2500);
  const auto a = first.planner.candidates().candidates();
  const auto b = second.planner.candidates().candidates();
  ASSERT_EQ(a.size(), b.size());
  ASSERT_GT(a.size(), 0u);
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].state, b[i].state);
    EXPECT_EQ(a[i].energy, b[i].energy);
    EXPECT_EQ(a[i].X_ObjectHand.matrix(), b[i].X_ObjectHand.matrix());
  }
  EXPECT_EQ(first.planner.statistics().evaluations, second.planner.statistics().evaluations);
  EXPECT_EQ(first.planner.statistics().candidates_admitted,
            second.planner.statistics().candidates_admitted);
  EXPECT_EQ(first.planner.current_state(), second.planner.current_state());
}

TEST(Stage1Planner, DifferentSeedsGiveDifferentCandidates) {
  Stage1Config other_seed;
  other_seed.seed = 2;
  BowlFixture first;
  BowlFixture second(other_seed);
  first.planner.step(500);
  second.planner.step(500);
  ASSERT_GT(first.planner.candidates().size(), 0u);
  ASSERT_GT(second.planner.candidates().size(), 0u);
  EXPECT_NE(first.planner.candidates()[0].state, second.planner.candidates()[0].state);
}

TEST(Stage1Planner, ResetWithTheSameSeedRepeatsTheSearch) {
  BowlFixture bowl;
  bowl.planner.step(700);
  const Candidate first_best = bowl.planner.candidates()[0];
  bowl.planner.reset(bowl.config.seed);
  EXPECT_EQ(bowl.planner.candidates().size(), 0u);
  bowl.planner.step(700);
  EXPECT_EQ(bowl.planner.candidates()[0].state, first_best.state);
}

TEST(Stage1Planner, ReannealsAfterTheConfiguredNumberOfSteps) {
  Stage1Config config;
  config.reanneal_after_steps = 300;
  BowlFixture bowl(config);
  bowl.planner.step(1000);
  EXPECT_EQ(bowl.planner.statistics().reanneals, 3u);
  EXPECT_EQ(bowl.planner.annealing_step(), config.annealing.initial_step + 100);
}

TEST(Stage1Planner, AnIllegalStartIsEscaped) {
  Stage1Config config;
  const ApproachSpace space(config.space);
  // Everything within a third of the space around the start is illegal, far
  // more than a cold neighbour can jump over.
  IllegalBall legality(space, space.default_state(), 0.35);
  BowlEnergy energy(space, bowl_centre(space), 1000.0, -1.0);
  Stage1Planner planner(config, legality, energy, some_reference());
  std::size_t steps = 0;
  while (!planner.current_legal() && steps < 50) {
    planner.step();
    ++steps;
  }
  EXPECT_TRUE(planner.current_legal());
  EXPECT_FALSE(planner.stuck());
  EXPECT_LE(legality.calls(), static_cast<long>(steps * config.max_neighbour_attempts + 1));
}

TEST(Stage1Planner, AStateThatStaysIllegalIsReportedInBoundedTime) {
  Stage1Config config;
  config.stuck_after_failed_steps = 20;
  const ApproachSpace space(config.space);
  IllegalBall legality(space, space.default_state(), 2.0);  // nothing is legal
  BowlEnergy energy(space, bowl_centre(space), 1000.0, -1.0);
  Stage1Planner planner(config, legality, energy, some_reference());
  const auto start = std::chrono::steady_clock::now();
  planner.step(200);
  const double elapsed_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  EXPECT_TRUE(planner.stuck());
  EXPECT_EQ(planner.statistics().failed_steps, 200u);
  EXPECT_EQ(planner.statistics().stuck_episodes, 1u);
  EXPECT_EQ(planner.statistics().consecutive_failed_steps, 200u);
  EXPECT_EQ(legality.calls(), static_cast<long>(1 + 200 * config.max_neighbour_attempts));
  EXPECT_EQ(energy.calls(), 0);
  EXPECT_EQ(planner.candidates().size(), 0u);
  EXPECT_EQ(planner.annealing_step(), config.annealing.initial_step);  // k does not advance
  EXPECT_LT(elapsed_s, 1.0);
}

TEST(Stage1Planner, RetargetingMovesCandidateWristPosesByTheSameRigidTransform) {
  BowlFixture original;
  BowlFixture moved;
  const Pose X_NewOld(Eigen::AngleAxisd(-1.1, Vector3(0.3, -1, 0.2).normalized()) *
                      Eigen::Translation3d(0.05, 0.4, -0.25));
  moved.planner.retarget(X_NewOld * some_reference());
  original.planner.step(1500);
  moved.planner.step(1500);
  const auto a = original.planner.candidates().candidates();
  const auto b = moved.planner.candidates().candidates();
  ASSERT_EQ(a.size(), b.size());
  ASSERT_GT(a.size(), 0u);
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_TRUE(b[i].X_ObjectHand.isApprox(X_NewOld * a[i].X_ObjectHand, 1e-12));
  }
}

TEST(Stage1Planner, RetargetKeepingTheHandPoseReExpressesTheState) {
  BowlFixture bowl;
  SearchState before = bowl.space.default_state();
  before.values[bowl.space.distance_index()] = 0.08;
  before.values[bowl.space.wrist1_index()] = 0.2;
  before.values[bowl.space.wrist2_index()] = -0.3;
  bowl.planner.set_current_state(before);
  const Pose X_ObjectHandBefore = bowl.planner.X_ObjectHand(before);
  // A new reference from which the same hand pose is the state `after`.
  SearchState after = before;
  after.values[bowl.space.distance_index()] = 0.03;
  after.values[bowl.space.wrist1_index()] = -0.4;
  after.values[bowl.space.wrist2_index()] = 0.1;
  const Pose X_ObjectNewReference =
      X_ObjectHandBefore * bowl.space.X_ReferenceHand(after).inverse();
  bowl.planner.retarget(X_ObjectNewReference, RetargetMode::keep_hand_pose);
  for (std::size_t i = 0; i < bowl.space.variable_count(); ++i) {
    EXPECT_NEAR(bowl.planner.current_state().values[i], after.values[i], 1e-9) << i;
  }
  EXPECT_TRUE(
      bowl.planner.X_ObjectHand(bowl.planner.current_state()).isApprox(X_ObjectHandBefore, 1e-9));
  EXPECT_EQ(bowl.planner.statistics().retargets, 1u);
}

TEST(Stage1Planner, RetargetWithAnObjectDistanceRerangesTheApproachDistance) {
  BowlFixture bowl;
  bowl.planner.retarget(some_reference(), 0.08, RetargetMode::follow_reference);
  const SearchVariable& distance = bowl.planner.space().variable(bowl.space.distance_index());
  EXPECT_DOUBLE_EQ(distance.max_value, 0.08);
  EXPECT_DOUBLE_EQ(bowl.planner.current_state().values[bowl.space.distance_index()], 0.04);
  bowl.planner.step(500);
  EXPECT_LE(bowl.planner.current_state().values[bowl.space.distance_index()], 0.08);
}

TEST(Stage1Planner, StepsAndRetargetsAllocateNothingAfterConstruction) {
  BowlFixture bowl;
  bowl.planner.step(10);
  test_support::AllocationScope scope;
  bowl.planner.step(3000);
  bowl.planner.retarget(some_reference() * Pose(Eigen::Translation3d(0, 0.01, 0)));
  bowl.planner.retarget(some_reference(), 0.1, RetargetMode::keep_hand_pose);
  bowl.planner.step(1000);
  bowl.planner.run_until(std::chrono::steady_clock::now() + std::chrono::milliseconds(5), 100000);
  EXPECT_EQ(scope.allocations(), 0u);
  EXPECT_GT(bowl.planner.candidates().size(), 0u);
}

TEST(Stage1Planner, RunUntilStopsAtTheDeadline) {
  BowlFixture bowl;
  EXPECT_EQ(bowl.planner.run_until(std::chrono::steady_clock::now(), 1000), 0u);
  const auto start = std::chrono::steady_clock::now();
  const std::size_t steps =
      bowl.planner.run_until(start + std::chrono::milliseconds(20), 100000000);
  const auto elapsed = std::chrono::steady_clock::now() - start;
  EXPECT_GT(steps, 0u);
  EXPECT_LT(steps, 100000000u);
  EXPECT_LT(elapsed, std::chrono::milliseconds(200));
  EXPECT_EQ(bowl.planner.run_until(start + std::chrono::hours(1), 37), 37u);
}

TEST(Stage1Planner, CandidatesAreNewestIdsAndUniqueWithinTheDistance) {
  BowlFixture bowl;
  bowl.planner.step(3000);
  const auto candidates = bowl.planner.candidates().candidates();
  for (std::size_t i = 0; i < candidates.size(); ++i) {
    for (std::size_t j = i + 1; j < candidates.size(); ++j) {
      EXPECT_NE(candidates[i].id, candidates[j].id);
      EXPECT_GE(bowl.planner.candidates().distance(candidates[i], candidates[j]),
                bowl.config.candidates.uniqueness_distance);
    }
  }
}

}  // namespace
}  // namespace planner::search
