// The planner's hold check on the real tester (ClosingGraspTester with
// HoldCheckConfig): an enveloping Barrett grasp of a cylinder is accepted by
// the closing and held by the check, with the verdict a fresh LiftTest gives;
// the check allocates nothing once the tester has run one (DESIGN.md §5: it
// runs on the tester's thread after arming); without the check configured
// every grasp is called held, as the interface documents.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <memory>

#include "fake_stages.hpp"
#include "planner/closing/clearance_field.hpp"
#include "planner/closing/lift_test.hpp"
#include "planner/closing/link_surface_samples.hpp"
#include "planner/models/hand_loader.hpp"
#include "planner/models/object_model.hpp"
#include "planner/models/ode_thread.hpp"
#include "planner/models/primitives.hpp"
#include "planner/models/signed_distance_field.hpp"
#include "planner/online/closing_grasp_tester.hpp"
#include "test_support/allocation_counter.hpp"

namespace {

using planner::Matrix3;
using planner::Pose;
using planner::Vector3;
namespace closing = planner::closing;
namespace models = planner::models;
namespace online = planner::online;

constexpr double kCylinderRadius_m = 0.035;
constexpr double kBarrettPalmOffset_m = 0.0835;  // wrist to palm face (barrett.urdf)

// The Barrett facing the cylinder's side from +x, palm face 25 mm off
// (plus an along-axis shift per id), fingers open: an enveloping grasp.
online::CandidatePreGrasp cylinder_candidate(std::uint64_t id) {
  Matrix3 R_ObjectHand;
  R_ObjectHand.col(0) = Vector3::UnitZ();
  R_ObjectHand.col(1) = Vector3::UnitY();
  R_ObjectHand.col(2) = -Vector3::UnitX();
  Pose X_ObjectHand = Pose::Identity();
  X_ObjectHand.linear() =
      Eigen::AngleAxisd(0.1, Vector3::UnitZ()).toRotationMatrix() * R_ObjectHand;
  X_ObjectHand.translation() = Vector3(kCylinderRadius_m + 0.025 + kBarrettPalmOffset_m, 0.0,
                                       0.01 * static_cast<double>(id));
  online::CandidatePreGrasp candidate;
  candidate.set_X_ObjectHand(X_ObjectHand);
  candidate.dof_count = 4;
  candidate.dofs_rad = {0.3, 0.0, 0.0, 0.0};
  candidate.id = id;
  return candidate;
}

class HoldCheck : public ::testing::Test {
 protected:
  HoldCheck()
      : ode_(),
        hand_(models::load_hand("barrett")),
        object_(models::make_object("cylinder", models::make_cylinder(kCylinderRadius_m, 0.15))),
        exact_(object_.mesh),
        clearance_(object_, exact_),
        samples_(hand_, closing::GraspCheckConfig{}.closing.sample_spacing_m) {}

  std::unique_ptr<online::ClosingGraspTester> tester(bool hold_check) {
    closing::GraspCheckConfig config;
    // Verdicts independent of the machine's speed (qemu-user included).
    config.closing.time_budget_ns = 10'000'000'000;
    online::HoldCheckConfig hold;
    hold.enabled = hold_check;
    auto made =
        std::make_unique<online::ClosingGraspTester>(hand_, object_, clearance_, samples_, config,
                                                     clock_, online::GraspRefinementConfig{}, hold);
    EXPECT_TRUE(made->begin_thread());
    return made;
  }

  // This thread's ODE set-up for the fresh LiftTest, outliving it and the
  // testers' own (a LiftTest must be destroyed before ODE is closed).
  models::OdeThreadScope ode_;
  models::HandModel hand_;
  models::ObjectModel object_;
  models::SignedDistanceField exact_;
  closing::ClearanceField clearance_;
  closing::LinkSurfaceSamples samples_;
  online_test::SteadyClock clock_;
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
    const bool accepted = checked->test(cylinder_candidate(1), again);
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
