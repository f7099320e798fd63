// closing_test::ClosingRig (the Barrett, a 35 mm cylinder, its fields and
// link samples) with a clock and a ClosingGraspTester factory, and the
// candidate that closes to a generic enveloping grasp of it: shared by the
// tests of stage 2's refinement and of the hold check.
#pragma once

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <memory>

#include "../closing/closing_fixture.hpp"
#include "fake_stages.hpp"
#include "planner/online/closing_grasp_tester.hpp"

namespace online_test {

inline constexpr double kCylinderRadius_m = 0.035;

// The Barrett facing the cylinder's side from +x, palm face 25 mm off, hand
// x along the cylinder's axis: closes to an enveloping grasp.
inline planner::online::CandidatePreGrasp cylinder_candidate(std::uint64_t id) {
  planner::Pose X_ObjectHand = closing_test::barrett_facing_minus_x(
      planner::Vector3(kCylinderRadius_m + 0.025 + closing_test::kBarrettPalmOffset_m, 0.0, 0.0));
  // Turned 10 deg about the cylinder's axis and 6 deg across it, off
  // centre: a generic grasp, not the symmetric one whose palm lies flush.
  X_ObjectHand.linear() = Eigen::AngleAxisd(0.17, planner::Vector3::UnitZ()).toRotationMatrix() *
                          Eigen::AngleAxisd(0.10, planner::Vector3::UnitY()).toRotationMatrix() *
                          X_ObjectHand.linear();
  X_ObjectHand.translation().y() += 0.008;
  planner::online::CandidatePreGrasp candidate;
  candidate.set_X_ObjectHand(X_ObjectHand);
  candidate.dof_count = 4;
  candidate.dofs_rad = {0.3, 0.0, 0.0, 0.0};
  candidate.id = id;
  return candidate;
}

struct CylinderClosingRig : closing_test::ClosingRig {
  CylinderClosingRig()
      : ClosingRig(planner::models::make_object(
            "cylinder", planner::models::make_cylinder(kCylinderRadius_m, 0.15))) {}

  // A tester set up on this thread. The verdicts must not depend on the
  // machine's speed: under qemu-user a closing can take longer than the
  // 20 ms default budget, and a closing stopped by its budget is no force
  // closure (the budget has its own tests in tests/closing).
  std::unique_ptr<planner::online::ClosingGraspTester> tester(
      planner::closing::GraspCheckConfig tester_config,
      const planner::online::GraspRefinementConfig& refine = {},
      const planner::online::HoldCheckConfig& hold = {}) {
    tester_config.closing.time_budget_ns = 10'000'000'000;
    auto made = std::make_unique<planner::online::ClosingGraspTester>(
        hand, object, field, samples, tester_config, clock, refine, hold);
    EXPECT_TRUE(made->begin_thread());
    return made;
  }

  SteadyClock clock;
};

}  // namespace online_test
