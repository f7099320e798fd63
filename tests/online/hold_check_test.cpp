// The planner's hold check on the real tester (ClosingGraspTester with
// HoldCheckConfig): an enveloping Barrett grasp of a cylinder is accepted by
// the closing and held by the check, with the verdict a fresh LiftTest gives;
// the check allocates nothing once the tester has run one (DESIGN.md §5: it
// runs on the tester's thread after arming); without the check configured
// every grasp is called held, as the interface documents.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <memory>

#include "cylinder_closing_rig.hpp"
#include "planner/closing/lift_test.hpp"
#include "planner/online/closing_grasp_tester.hpp"
#include "test_support/allocation_counter.hpp"

namespace {

namespace closing = planner::closing;
namespace models = planner::models;
namespace online = planner::online;

using online_test::cylinder_candidate;

class HoldCheck : public ::testing::Test {
 protected:
  std::unique_ptr<online::ClosingGraspTester> tester(bool hold_check) {
    online::HoldCheckConfig hold;
    hold.enabled = hold_check;
    return rig_.tester(closing::GraspCheckConfig{}, online::GraspRefinementConfig{}, hold);
  }
  online_test::CylinderClosingRig rig_;
  const models::HandModel& hand_ = rig_.hand;
  const models::ObjectModel& object_ = rig_.object;
};

TEST_F(HoldCheck, AnEnvelopingGraspIsHeldWithTheVerdictOfAFreshLiftTest) {
  auto checked = tester(true);
  online::TestedGrasp grasp;
  ASSERT_TRUE(checked->test(cylinder_candidate(0), grasp));
  EXPECT_FALSE(grasp.hold_checked);  // test() closes; the check is asked for separately
  const bool held = checked->check_hold(grasp);
  EXPECT_TRUE(grasp.hold_checked);
  EXPECT_EQ(grasp.held, held);
  EXPECT_TRUE(held);
  const std::size_t n = grasp.solution.dof_count;
  closing::LiftTest fresh(hand_, object_, closing::LiftTestConfig{});
  const closing::LiftTestResult reference =
      fresh.run(planner::from_row_major(grasp.solution.X_ObjectHand),
                std::span<const double>(grasp.solution.closed_dofs_rad.data(), n),
                std::span<const double>(grasp.breakaway_at.data(), n));
  EXPECT_EQ(reference.held, held);
  checked->end_thread();
}

TEST_F(HoldCheck, ClosingAndCheckingAllocateNothingAfterTheFirstCheck) {
  auto checked = tester(true);
  online::TestedGrasp grasp;
  ASSERT_TRUE(checked->test(cylinder_candidate(0), grasp));
  checked->check_hold(grasp);  // warm-up
  online::TestedGrasp again;
  {
    test_support::AllocationScope scope;
    const bool accepted = checked->test(cylinder_candidate(0), again);
    if (accepted) {
      checked->check_hold(again);
    }
    EXPECT_EQ(scope.allocations(), 0u);
    EXPECT_TRUE(accepted);
  }
  EXPECT_TRUE(again.hold_checked);
  checked->end_thread();
}

TEST_F(HoldCheck, WithoutTheCheckEveryGraspIsCalledHeld) {
  auto unchecked = tester(false);
  online::TestedGrasp grasp;
  ASSERT_TRUE(unchecked->test(cylinder_candidate(0), grasp));
  grasp.held = false;
  EXPECT_TRUE(unchecked->check_hold(grasp));
  EXPECT_TRUE(grasp.hold_checked && grasp.held);
  unchecked->end_thread();
}

}  // namespace
