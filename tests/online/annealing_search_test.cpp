// The stage-1 adapter of the on-line planner with real hands: candidates
// carry a full DOF vector even when the hand has more eigengrasps than the
// search varies (GraspIt!'s human hand has 6; two are searched).
#include "planner/online/annealing_search.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "planner/models/hand_loader.hpp"
#include "planner/models/object_set.hpp"
#include "planner/online/candidate_outbox.hpp"
#include "planner/online/online_grasp_planner.hpp"
#include "planner/online/stage2_bench.hpp"

namespace {

using planner::Pose;
using planner::Vector3;

// Our human model has the two Santello eigengrasps; four more (one DOF each)
// make the six-eigengrasp case the padding exists for.
planner::models::HandModel human_hand_with_six_eigengrasps() {
  planner::models::HandDescription description = planner::models::load_hand("human").description();
  for (std::size_t extra = 0; extra < 4; ++extra) {
    planner::models::Eigengrasp eigengrasp;
    eigengrasp.direction.assign(description.dofs.size(), 0.0);
    eigengrasp.direction[extra] = 1.0;
    eigengrasp.eigenvalue = 0.01;
    eigengrasp.min_amplitude = -0.1;
    eigengrasp.max_amplitude = 0.1;
    description.eigengrasps.eigengrasps.push_back(eigengrasp);
  }
  return planner::models::HandModel(std::move(description));
}

TEST(AnnealingSearch, HumanHandCandidatesHaveEveryDof) {
  const planner::models::HandModel hand = human_hand_with_six_eigengrasps();
  ASSERT_EQ(hand.eigengrasp_count(), 6u);
  const planner::models::ObjectModel object = planner::models::make_builtin_object("sphere");
  const planner::models::SignedDistanceField field(object.mesh);
  planner::online::AnnealingSearch search(hand, object, field, {});
  search.retarget(
      planner::online::wrist_pose_towards(hand, object.mass.center_of_mass_m, Vector3(0, 0, 1)));
  ASSERT_TRUE(search.begin_thread());
  planner::online::CandidateOutbox outbox(20);
  for (int slice = 0; slice < 20 && outbox.empty(); ++slice) {
    search.search(100, outbox);
  }
  search.end_thread();
  ASSERT_FALSE(outbox.empty());
  const planner::online::CandidatePreGrasp& best = outbox[0];
  EXPECT_EQ(best.dof_count, hand.dof_count());
  for (std::size_t d = 0; d < best.dof_count; ++d) {
    EXPECT_TRUE(std::isfinite(best.dofs_rad[d]));
    EXPECT_GE(best.dofs_rad[d], hand.dofs()[d].lower - 1e-9);
    EXPECT_LE(best.dofs_rad[d], hand.dofs()[d].upper + 1e-9);
  }
}

}  // namespace

namespace {

// Runs `slices` search slices of 100 steps; returns candidates forwarded.
std::size_t forwarded_in(planner::online::AnnealingSearch& search, int slices) {
  std::size_t forwarded = 0;
  for (int slice = 0; slice < slices; ++slice) {
    planner::online::CandidateOutbox outbox(1000);
    search.search(100, outbox);
    forwarded += outbox.size();
  }
  return forwarded;
}

// A novelty distance larger than any two pre-grasps can be apart lets one
// candidate through per target; 0 lets every one through; a retarget
// forgets what was sent.
TEST(AnnealingSearch, NearCopiesOfRecentCandidatesAreNotForwarded) {
  const planner::models::HandModel hand = planner::models::load_hand("barrett");
  const planner::models::ObjectModel object = planner::models::make_builtin_object("cylinder");
  const planner::models::SignedDistanceField field(object.mesh);
  const Pose target =
      planner::online::wrist_pose_towards(hand, object.mass.center_of_mass_m, Vector3(1, 0, 0));

  planner::online::AnnealingSearch every_one(
      hand, object, field, planner::online::online_search_config(), {.novelty_distance = 0.0});
  every_one.retarget(target);
  ASSERT_TRUE(every_one.begin_thread());
  EXPECT_GT(forwarded_in(every_one, 20), 5u);
  EXPECT_EQ(every_one.repeats_skipped(), 0u);
  every_one.end_thread();

  planner::online::AnnealingSearch one_per_target(
      hand, object, field, planner::online::online_search_config(), {.novelty_distance = 100.0});
  one_per_target.retarget(target);
  ASSERT_TRUE(one_per_target.begin_thread());
  EXPECT_EQ(forwarded_in(one_per_target, 20), 1u);
  EXPECT_GT(one_per_target.repeats_skipped(), 0u);
  Pose moved = target;
  moved.translation().z() += 0.01;
  one_per_target.retarget(moved);
  EXPECT_EQ(forwarded_in(one_per_target, 20), 1u);
  one_per_target.end_thread();
}

}  // namespace
