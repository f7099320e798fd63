// Stage 2's local refinement (GraspRefinementConfig): a candidate that
// closes to force closure under the epsilon threshold is re-closed from
// perturbed copies, and the first accepted copy is reported, within the
// configured perturbation; otherwise the test reports the plain closing.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <memory>

#include "cylinder_closing_rig.hpp"
#include "planner/online/closing_grasp_tester.hpp"
#include "test_support/allocation_counter.hpp"

namespace {

using planner::Matrix3;
using planner::Pose;
using planner::Vector3;
namespace closing = planner::closing;
namespace models = planner::models;
namespace online = planner::online;

using online_test::cylinder_candidate;
using online_test::kCylinderRadius_m;

class GraspRefinement : public ::testing::Test {
 protected:
  // A tester with the given threshold and refinement, set up on this thread.
  std::unique_ptr<online::ClosingGraspTester> tester(double epsilon_threshold,
                                                     const online::GraspRefinementConfig& refine) {
    closing::GraspCheckConfig config;
    config.epsilon_threshold = epsilon_threshold;
    return rig_.tester(config, refine);
  }

  // Epsilon of the candidate's plain closing (threshold 0, no refinement).
  double plain_epsilon(const online::CandidatePreGrasp& candidate) {
    auto plain = tester(0.0, {.attempts = 0});
    online::TestedGrasp result;
    EXPECT_TRUE(plain->test(candidate, result));
    EXPECT_TRUE(result.force_closure);
    plain->end_thread();
    return result.solution.epsilon;
  }

  online_test::CylinderClosingRig rig_;
  const planner::models::HandModel& hand_ = rig_.hand;
};

double rotation_angle_rad(const Pose& a, const Pose& b) {
  return Eigen::AngleAxisd(a.linear().transpose() * b.linear()).angle();
}

TEST_F(GraspRefinement, AGraspJustUnderTheThresholdIsRefinedIntoASolution) {
  const online::CandidatePreGrasp candidate = cylinder_candidate(7);
  const double epsilon = plain_epsilon(candidate);
  ASSERT_GT(epsilon, 0.0);
  const online::GraspRefinementConfig refine{.attempts = 32};
  auto refining = tester(epsilon + 1e-6, refine);
  online::TestedGrasp result;
  ASSERT_TRUE(refining->test(candidate, result));
  EXPECT_TRUE(result.refined);
  EXPECT_TRUE(result.force_closure);
  EXPECT_GT(result.solution.epsilon, epsilon + 1e-6);
  EXPECT_GE(result.refinement_closings, 1u);
  EXPECT_LE(result.refinement_closings, refine.attempts);
  // Within the perturbation: each pre-grasp DOF, and the hand's turn (the
  // closing's approach only translates the hand).
  for (std::size_t i = 0; i < candidate.dof_count; ++i) {
    EXPECT_LE(std::abs(result.solution.pregrasp_dofs_rad[i] - candidate.dofs_rad[i]),
              refine.max_dof_change_rad + 1e-12)
        << i;
  }
  EXPECT_LE(rotation_angle_rad(candidate.X_ObjectHand(),
                               planner::from_row_major(result.solution.X_ObjectHand)),
            refine.max_rotation_rad + 1e-9);
  refining->end_thread();
}

TEST_F(GraspRefinement, NoAttemptsMeansThePlainVerdict) {
  const online::CandidatePreGrasp candidate = cylinder_candidate(7);
  const double epsilon = plain_epsilon(candidate);
  auto plain = tester(epsilon + 1e-6, {.attempts = 0});
  online::TestedGrasp result;
  EXPECT_FALSE(plain->test(candidate, result));
  EXPECT_TRUE(result.force_closure);
  EXPECT_FALSE(result.refined);
  EXPECT_EQ(result.refinement_closings, 0u);
  EXPECT_DOUBLE_EQ(result.solution.epsilon, epsilon);
  plain->end_thread();
}

// Closing on nothing (the palm 15 cm off, beyond the 30 mm approach) gives
// no force closure: nothing to refine.
TEST_F(GraspRefinement, NoForceClosureIsNotRefined) {
  online::CandidatePreGrasp candidate = cylinder_candidate(7);
  Pose X_ObjectHand = candidate.X_ObjectHand();
  X_ObjectHand.translation().x() += 0.15;
  candidate.set_X_ObjectHand(X_ObjectHand);
  auto refining = tester(0.05, {.attempts = 8});
  online::TestedGrasp result;
  EXPECT_FALSE(refining->test(candidate, result));
  EXPECT_FALSE(result.force_closure);
  EXPECT_EQ(result.refinement_closings, 0u);
  refining->end_thread();
}

// The perturbations come from the candidate's id: the same candidate gives
// the same result (deterministic mode stays reproducible), another id may not.
TEST_F(GraspRefinement, TheSameCandidateGivesTheSameRefinement) {
  const online::CandidatePreGrasp candidate = cylinder_candidate(11);
  const double epsilon = plain_epsilon(candidate);
  auto refining = tester(epsilon + 1e-6, {.attempts = 32});
  online::TestedGrasp first;
  online::TestedGrasp second;
  const bool first_accepted = refining->test(candidate, first);
  const bool second_accepted = refining->test(candidate, second);
  ASSERT_TRUE(first.refined);  // else this would compare two plain closings
  EXPECT_EQ(first_accepted, second_accepted);
  EXPECT_EQ(first.refinement_closings, second.refinement_closings);
  EXPECT_EQ(first.solution.epsilon, second.solution.epsilon);
  EXPECT_EQ(first.solution.X_ObjectHand, second.solution.X_ObjectHand);
  refining->end_thread();
}

// From the first test after begin_thread() (no warm-up): DESIGN §5.
TEST_F(GraspRefinement, RefiningAllocatesNothingAfterSetUp) {
  const double epsilon = plain_epsilon(cylinder_candidate(7));
  auto refining = tester(epsilon + 1e-6, {.attempts = 8});
  online::TestedGrasp result;
  std::uint32_t refinement_closings = 0;
  test_support::AllocationScope scope;
  for (std::uint64_t id = 20; id < 24; ++id) {
    result = online::TestedGrasp{};
    refining->test(cylinder_candidate(id), result);
    refinement_closings += result.refinement_closings;
  }
  EXPECT_EQ(scope.allocations(), 0u);
  EXPECT_GT(refinement_closings, 0u);
  refining->end_thread();
}

// The turn pivots on the approach point (the palm face for the Barrett), so
// with no shift that point stays put however far the hand turns; a turn
// about the wrist would swing it by 83.5 mm x the angle. The shift moves it
// by at most max_shift_m along each axis across the approach, and the DOFs
// stay within their change and limits.
TEST_F(GraspRefinement, PerturbationsTurnAboutTheApproachPoint) {
  const online::CandidatePreGrasp candidate = cylinder_candidate(3);
  const Pose& X_HandApproach = hand_.X_HandApproach();
  const Vector3 p_ObjectApproach = candidate.X_ObjectHand() * X_HandApproach.translation();
  const Matrix3 R_ObjectApproach = candidate.X_ObjectHand().linear() * X_HandApproach.linear();
  std::uint64_t random = 5;
  Pose X_ObjectHand = Pose::Identity();
  std::array<double, planner::online::kMaxSolutionDofs> dofs_rad{};
  double largest_turn_rad = 0.0;
  for (int i = 0; i < 200; ++i) {
    online::perturb_candidate(hand_, candidate, {.max_rotation_rad = 0.5, .max_shift_m = 0.0},
                              random, X_ObjectHand, dofs_rad);
    EXPECT_LT((X_ObjectHand * X_HandApproach.translation() - p_ObjectApproach).norm(), 1e-12);
    largest_turn_rad =
        std::max(largest_turn_rad, rotation_angle_rad(candidate.X_ObjectHand(), X_ObjectHand));
    const online::GraspRefinementConfig shifted{.max_rotation_rad = 0.0, .max_shift_m = 0.005};
    online::perturb_candidate(hand_, candidate, shifted, random, X_ObjectHand, dofs_rad);
    const Vector3 moved_Approach = R_ObjectApproach.transpose() *
                                   (X_ObjectHand * X_HandApproach.translation() - p_ObjectApproach);
    EXPECT_LE(std::abs(moved_Approach.x()), shifted.max_shift_m + 1e-12);
    EXPECT_LE(std::abs(moved_Approach.y()), shifted.max_shift_m + 1e-12);
    EXPECT_LT(std::abs(moved_Approach.z()), 1e-12);  // never along the approach
    for (std::size_t d = 0; d < candidate.dof_count; ++d) {
      EXPECT_LE(std::abs(dofs_rad[d] - candidate.dofs_rad[d]), shifted.max_dof_change_rad + 1e-12);
      EXPECT_GE(dofs_rad[d], hand_.dofs()[d].lower);
      EXPECT_LE(dofs_rad[d], hand_.dofs()[d].upper);
    }
  }
  EXPECT_GT(largest_turn_rad, 0.4);  // the turns did cover the range
}

}  // namespace
