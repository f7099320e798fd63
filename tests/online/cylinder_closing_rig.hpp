// A Barrett and a 35 mm cylinder with everything a ClosingGraspTester
// needs (distance field, clearance field, link samples, clock), and the
// candidate that closes to a generic enveloping grasp of it: shared by the
// tests of stage 2's refinement and of the hold check.
#pragma once

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <memory>

#include "fake_stages.hpp"
#include "planner/closing/clearance_field.hpp"
#include "planner/closing/link_surface_samples.hpp"
#include "planner/models/hand_loader.hpp"
#include "planner/models/object_model.hpp"
#include "planner/models/ode_thread.hpp"
#include "planner/models/primitives.hpp"
#include "planner/models/signed_distance_field.hpp"
#include "planner/online/closing_grasp_tester.hpp"

namespace online_test {

inline constexpr double kCylinderRadius_m = 0.035;
inline constexpr double kBarrettPalmOffset_m = 0.0835;  // wrist to palm face (barrett.urdf)

// The Barrett facing the cylinder's side from +x, palm face 25 mm off, hand
// x along the cylinder's axis: closes to an enveloping grasp.
inline planner::online::CandidatePreGrasp cylinder_candidate(std::uint64_t id) {
  planner::Pose X_ObjectHand = planner::Pose::Identity();
  planner::Matrix3 R_ObjectHand;
  R_ObjectHand.col(0) = planner::Vector3::UnitZ();
  R_ObjectHand.col(1) = planner::Vector3::UnitY();
  R_ObjectHand.col(2) = -planner::Vector3::UnitX();
  X_ObjectHand.linear() = R_ObjectHand;
  X_ObjectHand.translation() =
      planner::Vector3(kCylinderRadius_m + 0.025 + kBarrettPalmOffset_m, 0.0, 0.0);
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

struct CylinderClosingRig {
  CylinderClosingRig()
      : hand(planner::models::load_hand("barrett")),
        object(planner::models::make_object(
            "cylinder", planner::models::make_cylinder(kCylinderRadius_m, 0.15))),
        exact(object.mesh),
        clearance(object, exact),
        samples(hand, planner::closing::GraspCheckConfig{}.closing.sample_spacing_m) {}

  // A tester set up on this thread. The verdicts must not depend on the
  // machine's speed: under qemu-user a closing can take longer than the
  // 20 ms default budget, and a closing stopped by its budget is no force
  // closure (the budget has its own tests in tests/closing).
  std::unique_ptr<planner::online::ClosingGraspTester> tester(
      planner::closing::GraspCheckConfig config,
      const planner::online::GraspRefinementConfig& refine = {},
      const planner::online::HoldCheckConfig& hold = {}) {
    config.closing.time_budget_ns = 10'000'000'000;
    auto made = std::make_unique<planner::online::ClosingGraspTester>(
        hand, object, clearance, samples, config, clock, refine, hold);
    EXPECT_TRUE(made->begin_thread());
    return made;
  }

  // This thread's ODE set-up, outliving the testers' own and any LiftTest
  // a test makes (a LiftTest must be destroyed before ODE is closed).
  planner::models::OdeThreadScope ode;
  planner::models::HandModel hand;
  planner::models::ObjectModel object;
  planner::models::SignedDistanceField exact;
  planner::closing::ClearanceField clearance;
  planner::closing::LinkSurfaceSamples samples;
  SteadyClock clock;
};

}  // namespace online_test
