// PostureValidity (the volumetric check on every accepted grasp) judged by a
// second method: the analytic depth of the thin-part solids
// (tests/support/thin_part_solids.hpp) sampled on a dense grid through every
// link's volume. The check must never call a posture shallower than the
// oracle finds it (beyond its stated resolution and the mesh's faceting),
// must agree with it to within a fraction of a millimetre, and must cost one
// lookup per shape when the hand is clear.
#include "planner/closing/posture_validity.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "planner/models/hand_loader.hpp"
#include "planner/models/object_model.hpp"
#include "planner/models/signed_distance_field.hpp"
#include "test_support/allocation_counter.hpp"
#include "thin_part_solids.hpp"

namespace {

using planner::Matrix3;
using planner::Pose;
using planner::Vector3;
using planner::closing::ClearanceField;
using planner::closing::LinkPenetration;
using planner::closing::PostureValidity;

constexpr double kResolution_m = 2.5e-4;
// The meshes facet the analytic solids (ring 64 x 32 segments: at most
// 0.06 mm inside the true surface) and the oracle's 1 mm grid can miss the
// true deepest point by a little where the depth peaks inside a face.
constexpr double kFaceting_m = 1e-4;
constexpr double kAgreement_m = 6e-4;

Pose random_pose_near(const planner::models::ObjectModel& object, std::mt19937_64& random) {
  std::normal_distribution<double> normal;
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  const Eigen::Quaterniond q(normal(random), normal(random), normal(random), normal(random));
  Pose X_ObjectHand = Pose::Identity();
  X_ObjectHand.linear() = q.normalized().toRotationMatrix();
  X_ObjectHand.translation() =
      object.mass.center_of_mass_m +
      object.max_radius_m * Vector3(unit(random), unit(random), unit(random));
  return X_ObjectHand;
}

struct Scene {
  explicit Scene(const thin_part::Solid& solid_in)
      : solid(solid_in),
        hand(planner::models::load_hand("barrett")),
        object(planner::models::make_object(solid.name, solid.mesh())),
        exact(object.mesh),
        field(object, exact),
        validity(hand, field, kResolution_m, 2'000'000) {}
  thin_part::Solid solid;
  planner::models::HandModel hand;
  planner::models::ObjectModel object;
  planner::models::SignedDistanceField exact;
  ClearanceField field;
  PostureValidity validity;
};

TEST(PostureValidity, AgreesWithTheAnalyticDepthOnRandomPosturesOfEveryThinPart) {
  std::size_t deep_postures = 0;
  for (const thin_part::Solid& solid : thin_part::standard_solids()) {
    Scene scene(solid);
    std::mt19937_64 random(11);
    std::vector<double> dofs(scene.hand.dof_count());
    std::vector<Pose> X_ObjectLink(scene.hand.link_count());
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    for (int trial = 0; trial < 40; ++trial) {
      for (std::size_t d = 0; d < dofs.size(); ++d) {
        const auto& dof = scene.hand.dofs()[d];
        dofs[d] = dof.lower + unit(random) * (dof.upper - dof.lower);
      }
      ASSERT_TRUE(scene.hand.forward_kinematics(dofs, random_pose_near(scene.object, random),
                                                X_ObjectLink));
      const LinkPenetration checked = scene.validity.deepest(X_ObjectLink);
      const thin_part::Penetration oracle =
          thin_part::deepest_link_point(scene.hand, X_ObjectLink, solid, 0.001);
      ASSERT_FALSE(checked.capped) << solid.name << " trial " << trial;
      // Never shallower than the truth by more than the stated resolution.
      EXPECT_GE(checked.depth_m + kResolution_m + kFaceting_m, oracle.depth_m)
          << solid.name << " trial " << trial;
      // And close to it wherever either sees a real penetration.
      if (oracle.depth_m > 2.0 * kResolution_m) {
        EXPECT_NEAR(checked.depth_m, oracle.depth_m, kAgreement_m)
            << solid.name << " trial " << trial;
        deep_postures += oracle.depth_m > 1e-3 ? 1 : 0;
      }
    }
  }
  // The random postures reach deep into the solids: the test is not vacuous.
  EXPECT_GT(deep_postures, 100u);
}

TEST(PostureValidity, CatchesALinkWhollyInsideThatNoTriangleCrosses) {
  // A plate 30 mm thick and a fingertip (69 x 20 x 23 mm) sunk into it:
  // rotated so its 20 mm side is vertical, the whole distal box fits inside.
  thin_part::Solid slab{thin_part::Solid::Kind::plate, "slab", 0.30, 0.30, 0.030};
  Scene scene(slab);
  const int distal = scene.hand.link_index("f1_distal");
  ASSERT_GE(distal, 0);
  std::vector<Pose> X_ObjectLink(scene.hand.link_count(), Pose::Identity());
  for (Pose& X : X_ObjectLink)
    X.translation() = Vector3(0.0, 0.0, 1.0);  // far above
  // The box's 19.9 mm side (its y) onto object z: columns are the box axes.
  const Vector3 size = scene.hand.links()[static_cast<std::size_t>(distal)].shapes[0].box_size_m;
  ASSERT_LT(size.y(), 0.025);
  Pose X_ObjectDistal = Pose::Identity();
  X_ObjectDistal.linear().col(0) = Vector3::UnitX();
  X_ObjectDistal.linear().col(1) = Vector3::UnitZ();
  X_ObjectDistal.linear().col(2) = -Vector3::UnitY();
  const Pose X_LinkShape =
      scene.hand.links()[static_cast<std::size_t>(distal)].shapes[0].X_LinkShape;
  X_ObjectLink[static_cast<std::size_t>(distal)] = X_ObjectDistal * X_LinkShape.inverse();
  const thin_part::Penetration oracle =
      thin_part::deepest_link_point(scene.hand, X_ObjectLink, slab, 0.0005);
  ASSERT_GT(oracle.depth_m, 0.004) << "the fingertip should sit wholly inside the slab";
  const LinkPenetration checked = scene.validity.deepest(X_ObjectLink);
  EXPECT_EQ(checked.link, distal);
  EXPECT_NEAR(checked.depth_m, oracle.depth_m, kAgreement_m);
}

TEST(PostureValidity, AClearHandCostsOneLookupPerShapeAndNoAllocation) {
  Scene scene(thin_part::standard_solids().front());
  std::vector<double> dofs(scene.hand.dof_count(), 0.0);
  std::vector<Pose> X_ObjectLink(scene.hand.link_count());
  Pose X_ObjectHand = Pose::Identity();
  X_ObjectHand.translation() = Vector3(0.0, 0.0, 0.5);
  ASSERT_TRUE(scene.hand.forward_kinematics(dofs, X_ObjectHand, X_ObjectLink));
  std::size_t shapes = 0;
  for (const auto& link : scene.hand.links())
    shapes += link.shapes.size();
  const test_support::AllocationScope counter;
  const LinkPenetration checked = scene.validity.deepest(X_ObjectLink);
  EXPECT_EQ(counter.allocations(), 0u);
  EXPECT_EQ(checked.depth_m, 0.0);
  EXPECT_EQ(checked.link, -1);
  EXPECT_EQ(checked.lookups, shapes);
}

TEST(PostureValidity, ALookupCapIsReportedNotSilent) {
  Scene scene(thin_part::standard_solids().front());
  const PostureValidity tiny(scene.hand, scene.field, kResolution_m, 3);
  std::vector<double> dofs(scene.hand.dof_count(), 0.0);
  std::vector<Pose> X_ObjectLink(scene.hand.link_count());
  ASSERT_TRUE(scene.hand.forward_kinematics(dofs, Pose::Identity(), X_ObjectLink));
  EXPECT_TRUE(tiny.deepest(X_ObjectLink).capped);
}

}  // namespace
