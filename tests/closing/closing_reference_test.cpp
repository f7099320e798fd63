// The closer's large steps against a fine-step reference (issue 19: a faster
// closing must stay exact-conservative, no first contact missed). The same
// HandCloser runs twice from each random approach on the thin-part solids
// (rings, plates, an L-plate, a thin-walled cup): once with the shipped
// ClosingConfig, once with steps a tenth as long (advancement 0.3 of the
// clearance, at most 1 mm, at least 0.2 mm of link motion). A step that
// jumped over a first contact would leave the fast closing further along
// than the reference, or deeper inside the solid by the analytic oracle.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "planner/closing/clearance_field.hpp"
#include "planner/closing/grasp_check.hpp"
#include "planner/closing/link_surface_samples.hpp"
#include "planner/models/hand_loader.hpp"
#include "planner/models/object_model.hpp"
#include "planner/models/ode_thread.hpp"
#include "planner/models/signed_distance_field.hpp"
#include "planner/models/triangle_mesh.hpp"
#include "thin_part_solids.hpp"

namespace {

using planner::Matrix3;
using planner::Pose;
using planner::Vector3;
using planner::closing::ClosingStatus;

Vector3 random_unit(std::mt19937_64& random) {
  std::normal_distribution<double> normal;
  return Vector3(normal(random), normal(random), normal(random)).normalized();
}

planner::closing::GraspCheckConfig fine_reference() {
  planner::closing::GraspCheckConfig config;
  config.closing.advancement_fraction = 0.3;
  config.closing.max_step_motion_m = 0.001;
  config.closing.min_step_motion_m = 0.0002;
  config.closing.max_steps = 20000;
  return config;
}

// The shipped large steps rely on this (closing_config.hpp): a step of
// min_step_motion_m checked only at its end cannot pass wholly through a
// link shape thinner than that.
TEST(ClosingReference, EveryBuiltInHandLinkShapeIsThickerThanTheLargestUncheckedStep) {
  const double step_m = planner::closing::ClosingConfig{}.min_step_motion_m;
  for (const std::string& name : planner::models::builtin_hand_names()) {
    const planner::models::HandModel hand = planner::models::load_hand(name);
    for (const planner::models::Link& link : hand.links()) {
      for (const planner::models::CollisionShape& shape : link.shapes) {
        using Type = planner::models::CollisionShape::Type;
        double thinnest_m = 0.0;
        switch (shape.type) {
          case Type::box:
            thinnest_m = shape.box_size_m.minCoeff();
            break;
          case Type::sphere:
          case Type::cylinder:
          case Type::capsule:
            thinnest_m = 2.0 * shape.radius_m;
            break;
          case Type::mesh: {  // its box's thinnest side (never below its true thickness)
            const planner::models::Aabb box = planner::models::bounds(*shape.mesh);
            thinnest_m = (box.max - box.min).minCoeff();
            break;
          }
        }
        EXPECT_GT(thinnest_m, 2.0 * step_m) << name << " link " << link.name;
      }
    }
  }
}

TEST(ClosingReference, LargeStepsFindTheSameFirstContactsAsFineStepsOnThinParts) {
  const planner::models::OdeThreadScope ode;
  const planner::models::HandModel hand = planner::models::load_hand("barrett");
  const planner::closing::GraspCheckConfig fast_config;
  const planner::closing::GraspCheckConfig fine_config = fine_reference();
  constexpr int kApproachesPerSolid = 30;
  int compared = 0;
  int agreeing = 0;
  int fast_further = 0;
  int fast_deeper = 0;
  int approach_further = 0;
  double fast_steps = 0.0;
  double fine_steps = 0.0;
  for (const thin_part::Solid& solid : thin_part::standard_solids()) {
    const planner::models::ObjectModel object =
        planner::models::make_object(solid.name, solid.mesh());
    const planner::models::SignedDistanceField exact(object.mesh);
    const planner::closing::ClearanceField field(object, exact);
    const planner::closing::LinkSurfaceSamples samples(hand, fast_config.closing.sample_spacing_m);
    planner::closing::GraspCheck fast(hand, object, field, samples, fast_config, nullptr);
    planner::closing::GraspCheck fine(hand, object, field, samples, fine_config, nullptr);
    std::mt19937_64 random(7);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    std::vector<Pose> X_ObjectLink(hand.link_count());
    std::vector<double> dofs(hand.dof_count());
    for (int trial = 0; trial < kApproachesPerSolid; ++trial) {
      // A random approach: direction, aim off the centre, roll, spread and
      // partly closed fingers; the palm walked in until the hand would touch,
      // then backed off 4-29 mm (as thin_part_diagnostic does).
      const Vector3 from = random_unit(random);
      const Vector3 aim = object.mass.center_of_mass_m + 0.3 * object.max_radius_m *
                                                             (2.0 * unit(random) - 1.0) *
                                                             random_unit(random);
      Matrix3 R;
      R.col(2) = -from;
      R.col(0) = random_unit(random).cross(from).normalized();
      R.col(1) = R.col(2).cross(R.col(0));
      Pose X_ObjectApproach = Pose::Identity();
      X_ObjectApproach.linear() = R;
      for (std::size_t d = 0; d < hand.dof_count(); ++d) {
        const planner::models::Dof& dof = hand.dofs()[d];
        const double share = dof.closing_velocity_per_s == 0.0 ? 1.0 : 0.3;
        dofs[d] = dof.lower + share * unit(random) * (dof.upper - dof.lower);
      }
      double t = object.max_radius_m + 0.25;
      for (; t > -0.05; t -= 0.002) {
        X_ObjectApproach.translation() = aim + t * from;
        hand.forward_kinematics(dofs, X_ObjectApproach * hand.X_HandApproach().inverse(),
                                X_ObjectLink);
        if (fast.world().hand_collides(X_ObjectLink)) {
          break;
        }
      }
      X_ObjectApproach.translation() = aim + (t + 0.004 + 0.025 * unit(random)) * from;
      const Pose X_ObjectHand = X_ObjectApproach * hand.X_HandApproach().inverse();
      fast.check(X_ObjectHand, dofs);
      fine.check(X_ObjectHand, dofs);
      if (fast.closing().status != ClosingStatus::converged ||
          fine.closing().status != ClosingStatus::converged) {
        continue;
      }
      ++compared;
      fast_steps += static_cast<double>(fast.closing().steps);
      fine_steps += static_cast<double>(fine.closing().steps);
      // 0.01 rad: about 1 mm at a Barrett fingertip, ten contact tolerances.
      double worst_rad = 0.0;
      for (std::size_t d = 0; d < hand.dof_count(); ++d) {
        const double sign = hand.dofs()[d].closing_velocity_per_s >= 0.0 ? 1.0 : -1.0;
        const double ahead_rad = sign * (fast.closing().dofs[d] - fine.closing().dofs[d]);
        worst_rad = std::max(worst_rad, std::abs(ahead_rad));
        fast_further += ahead_rad > 0.01 ? 1 : 0;
      }
      const double moved_ahead_m =
          fast.closing().approach_moved_m - fine.closing().approach_moved_m;
      const double moved_apart_m = std::abs(moved_ahead_m);
      // Both locate the approach's first touch to the contact tolerance.
      approach_further += moved_ahead_m > 2.0 * fast_config.closing.contact_tolerance_m ? 1 : 0;
      const bool agree = worst_rad <= 0.01 && moved_apart_m <= 0.001;
      agreeing += agree ? 1 : 0;
      if (!agree) {
        std::printf("%s trial %d: approach %.2f vs %.2f mm, DOFs", solid.name.c_str(), trial,
                    1e3 * fast.closing().approach_moved_m, 1e3 * fine.closing().approach_moved_m);
        for (std::size_t d = 0; d < hand.dof_count(); ++d) {
          std::printf(" %.4f/%.4f", fast.closing().dofs[d], fine.closing().dofs[d]);
        }
        std::printf("\n");
      }
      const double fast_depth_m =
          thin_part::deepest_link_point(hand, fast.link_poses(), solid, 0.001).depth_m;
      const double fine_depth_m =
          thin_part::deepest_link_point(hand, fine.link_poses(), solid, 0.001).depth_m;
      fast_deeper += fast_depth_m > fine_depth_m + 0.001 ? 1 : 0;
    }
  }
  RecordProperty("compared", compared);
  RecordProperty("agreeing", agreeing);
  std::printf("compared %d closings: %d agree, %d DOFs further, %d deeper; steps %.1f vs %.1f\n",
              compared, agreeing, fast_further, fast_deeper, fast_steps / compared,
              fine_steps / compared);
  ASSERT_GE(compared, 150);
  // A link ending inside the solid: never.
  EXPECT_EQ(fast_deeper, 0);
  EXPECT_EQ(approach_further, 0);
  // A jumped-over contact leaves the finger further closed, past the part
  // (not inside it: with 50 mm steps this test saw 12 of 240 further, none
  // deeper). A finger may also end elsewhere honestly: where it grazes an
  // edge, the approach's end (equal to the 0.1 mm tolerance, not to the bit)
  // decides whether it catches. Measured at the commit that added this
  // test: 1 of 240 further by over 0.01 rad (plate_10 trial 6, a 0.027 rad
  // difference after approaches 0.06 mm apart), 1 behind (plate_30).
  EXPECT_LE(fast_further, compared / 100);
  EXPECT_GE(agreeing, compared * 95 / 100);
  EXPECT_LT(fast_steps, 0.2 * fine_steps);  // the point of the large steps
}

}  // namespace
