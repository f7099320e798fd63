// The third-party BH8-282 URDF (Robotnik, BSD; ../shared/models) loads with
// its package:// Collada meshes and its kinematics agree with our Barrett.
//
// Alignment: the two models use different base frames (Robotnik's palm
// origin is 24.9 mm below the finger bases, ours is the wrist, 84 mm below).
// We fit the rigid transform (Umeyama, no scale) that maps their three
// proximal-joint origins onto ours at the open posture, then compare at
// other postures. Their URDF names no fingertip point, so we put the DH tip
// (A3 = 50 mm along the distal link, Phi3 = 42 deg, on the finger's
// mid-plane) into their distal frame; their tip mesh reaches 58.9 mm along
// that line, i.e. 50 mm plus the 9.5 mm pad rounding.
//
// Tolerances: distal joints 3.5 mm (their distal joint sits 3 mm off the
// link line and their proximal link is 69.94 mm, not 70); fingertips 5 mm
// (that, plus their distal coupling 0.344 vs 1/3: 0.027 rad * 50 mm = 1.3 mm
// at full closure).
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <filesystem>
#include <numbers>
#include <random>

#include "planner/models/collision_world.hpp"
#include "planner/models/hand_loader.hpp"
#include "planner/models/object_set.hpp"
#include "planner/models/ode_thread.hpp"
#include "test_support/allocation_counter.hpp"
#include "test_support/random_posture.hpp"

namespace planner::models {
namespace {

const std::string kSharedModels = std::string(HAND_SHARED_DIR) + "/models";
const std::string kUrdf = kSharedModels + "/barrett_hand_description/urdf/bh282.urdf";

class ThirdPartyBarrett : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!std::filesystem::exists(kUrdf)) {
      GTEST_SKIP() << kUrdf << " is absent (the shared third-party models are not checked out)";
    }
    theirs_ = std::make_unique<HandModel>(load_hand(kUrdf, PackagePath({kSharedModels})));
  }

  // Their DOFs in our order: spread, F1, F2, F3.
  std::vector<double> their_dofs(const std::array<double, 4>& ours) const {
    std::vector<double> dofs(theirs_->dof_count(), 0.0);
    const char* names[4] = {"bh_j11_joint", "bh_j12_joint", "bh_j22_joint", "bh_j32_joint"};
    for (std::size_t i = 0; i < 4; ++i) {
      dofs[static_cast<std::size_t>(theirs_->dof_index(names[i]))] = ours[i];
    }
    return dofs;
  }

  std::unique_ptr<HandModel> theirs_;
  HandModel ours_ = load_hand("barrett");
  const char* their_proximal_[3] = {"bh_finger_12_link", "bh_finger_22_link", "bh_finger_32_link"};
  const char* their_distal_[3] = {"bh_finger_13_link", "bh_finger_23_link", "bh_finger_33_link"};
  const char* our_proximal_[3] = {"f1_proximal", "f2_proximal", "f3_proximal"};
  const char* our_distal_[3] = {"f1_distal", "f2_distal", "f3_distal"};
};

TEST_F(ThirdPartyBarrett, LoadsWithCoupledJointsAndMeshGeometry) {
  EXPECT_EQ(theirs_->joint_count(), 8u);
  EXPECT_EQ(theirs_->dof_count(), 4u);  // the mimics leave spread + 3 fingers
  std::size_t mesh_links = 0;
  for (const Link& link : theirs_->links()) {
    for (const CollisionShape& shape : link.shapes) {
      ASSERT_EQ(shape.type, CollisionShape::Type::mesh);
      EXPECT_GT(shape.mesh->triangles.size(), 100u) << link.name;
      ++mesh_links;
    }
  }
  EXPECT_EQ(mesh_links, 10u);  // palm and 9 finger links
}

TEST_F(ThirdPartyBarrett, FingertipsAgreeWithOursAfterAligningBaseFrames) {
  std::vector<Pose> X_TheirLink(theirs_->link_count());
  std::vector<Pose> X_OurLink(ours_.link_count());
  // Fit the base alignment at the open posture from the proximal joints.
  ASSERT_TRUE(theirs_->forward_kinematics(their_dofs({0, 0, 0, 0}), Pose::Identity(), X_TheirLink));
  ASSERT_TRUE(ours_.forward_kinematics(std::array<double, 4>{}, Pose::Identity(), X_OurLink));
  Eigen::Matrix3d their_points;
  Eigen::Matrix3d our_points;
  for (int f = 0; f < 3; ++f) {
    their_points.col(f) =
        X_TheirLink[static_cast<std::size_t>(theirs_->link_index(their_proximal_[f]))]
            .translation();
    our_points.col(f) =
        X_OurLink[static_cast<std::size_t>(ours_.link_index(our_proximal_[f]))].translation();
  }
  const Pose X_OursTheirs(Eigen::umeyama(their_points, our_points, false));
  // Their distal frame at the open posture carries no bend; ours has Phi3.
  // Place the DH tip in their distal frame through the open-posture poses.
  std::array<Vector3, 3> tip_in_their_distal;
  for (int f = 0; f < 3; ++f) {
    const Pose& X_OurDistal = X_OurLink[static_cast<std::size_t>(ours_.link_index(our_distal_[f]))];
    const Vector3 our_tip = X_OurDistal * ours_.fingertips()[static_cast<std::size_t>(f)].point_m;
    const Pose& X_TheirDistal =
        X_TheirLink[static_cast<std::size_t>(theirs_->link_index(their_distal_[f]))];
    // Direction and length from the DH table, origin at their distal joint.
    const Vector3 direction = (our_tip - X_OurDistal.translation()).normalized();
    const Vector3 their_tip = (X_OursTheirs * X_TheirDistal).translation() + 0.05 * direction;
    tip_in_their_distal[static_cast<std::size_t>(f)] =
        (X_OursTheirs * X_TheirDistal).inverse() * their_tip;
  }
  double worst_joint_m = 0.0;
  double worst_tip_m = 0.0;
  const std::array<std::array<double, 4>, 5> postures = {{{0.0, 0.5, 0.5, 0.5},
                                                          {0.0, 1.5, 1.0, 2.0},
                                                          {std::numbers::pi / 2, 1.2, 1.2, 0.3},
                                                          {0.4, 2.44, 2.44, 2.44},
                                                          {3.0, 0.8, 0.1, 1.7}}};
  for (const auto& posture : postures) {
    ASSERT_TRUE(theirs_->forward_kinematics(their_dofs(posture), X_OursTheirs, X_TheirLink));
    ASSERT_TRUE(ours_.forward_kinematics(posture, Pose::Identity(), X_OurLink));
    for (int f = 0; f < 3; ++f) {
      const Pose& X_TheirDistal =
          X_TheirLink[static_cast<std::size_t>(theirs_->link_index(their_distal_[f]))];
      const Pose& X_OurDistal =
          X_OurLink[static_cast<std::size_t>(ours_.link_index(our_distal_[f]))];
      const double joint_error = (X_TheirDistal.translation() - X_OurDistal.translation()).norm();
      const Vector3 our_tip = X_OurDistal * ours_.fingertips()[static_cast<std::size_t>(f)].point_m;
      const Vector3 their_tip = X_TheirDistal * tip_in_their_distal[static_cast<std::size_t>(f)];
      const double tip_error = (their_tip - our_tip).norm();
      EXPECT_LT(joint_error, 0.0035) << "finger " << f + 1 << " posture " << posture[0] << " "
                                     << posture[1] << " " << posture[2] << " " << posture[3];
      EXPECT_LT(tip_error, 0.005) << "finger " << f + 1 << " posture " << posture[0] << " "
                                  << posture[1] << " " << posture[2] << " " << posture[3];
      worst_joint_m = std::max(worst_joint_m, joint_error);
      worst_tip_m = std::max(worst_tip_m, tip_error);
    }
  }
  RecordProperty("worst_distal_joint_mm", std::to_string(worst_joint_m * 1000.0));
  RecordProperty("worst_fingertip_mm", std::to_string(worst_tip_m * 1000.0));
  std::printf("third-party BH8-282 vs ours: worst distal joint %.2f mm, worst fingertip %.2f mm\n",
              worst_joint_m * 1000.0, worst_tip_m * 1000.0);
}

TEST_F(ThirdPartyBarrett, MeshLinksCollideInOdeAsHullsAndAsExactTrimeshes) {
  OdeThreadScope ode;
  const ObjectModel book = make_builtin_object("book");
  for (const MeshLinkCollision mode :
       {MeshLinkCollision::convex_hull, MeshLinkCollision::exact_trimesh}) {
    SCOPED_TRACE(mode == MeshLinkCollision::convex_hull ? "hull" : "trimesh");
    CollisionWorldOptions options;
    options.mesh_links = mode;
    CollisionWorld world(*theirs_, book, options);
    std::vector<Pose> X_ObjectLink(theirs_->link_count());
    Pose X_ObjectHand = Pose::Identity();
    X_ObjectHand.linear() =
        Eigen::AngleAxisd(std::numbers::pi, Vector3::UnitX()).toRotationMatrix();
    // Their palm is 60 mm high from its base: 30 mm above the book top it is
    // clear; 2 mm into it, it collides.
    X_ObjectHand.translation() = Vector3(0, 0, 0.035 + 0.06 + 0.03);
    ASSERT_TRUE(theirs_->forward_kinematics(their_dofs({0, 0, 0, 0}), X_ObjectHand, X_ObjectLink));
    EXPECT_FALSE(world.hand_collides(X_ObjectLink));
    X_ObjectHand.translation() = Vector3(0, 0, 0.035 + 0.06 - 0.002);
    ASSERT_TRUE(theirs_->forward_kinematics(their_dofs({0, 0, 0, 0}), X_ObjectHand, X_ObjectLink));
    const LinkMask palm = LinkMask{1} << theirs_->link_index("bh_base_link");
    EXPECT_TRUE(world.hand_collides(X_ObjectLink, palm));
    // The palm's face on the book top: upward contacts about 2 mm deep.
    std::array<CollisionContact, 32> contacts{};
    const std::size_t count = world.contacts(X_ObjectLink, palm, contacts);
    ASSERT_GT(count, 0u);
    if (mode == MeshLinkCollision::convex_hull) {
      for (std::size_t i = 0; i < count; ++i) {
        EXPECT_GT(contacts[i].normal.z(), 0.99) << i;
        EXPECT_NEAR(contacts[i].depth_m, 0.002, 0.0005) << i;
      }
    }
  }
}

// Random postures around the box's foot (table, object, self-collision).
class ThirdPartyBarrettOverBox : public ThirdPartyBarrett {
 protected:
  void SetUp() override {
    ThirdPartyBarrett::SetUp();
    if (IsSkipped()) {
      return;
    }
    X_ObjectLink_.resize(theirs_->link_count());
  }
  // false when FK fails.
  bool random_posture(std::mt19937_64& random) {
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    std::normal_distribution<double> normal;
    std::vector<double> dofs(theirs_->dof_count());
    test_support::random_dofs(*theirs_, random, unit, dofs);
    Pose X_ObjectHand = Pose::Identity();
    X_ObjectHand.linear() = test_support::random_rotation(random, normal);
    X_ObjectHand.translation() =
        Vector3(0.2 * (unit(random) - 0.5), 0.2 * (unit(random) - 0.5), 0.12 * unit(random) - 0.02);
    return theirs_->forward_kinematics(dofs, X_ObjectHand, X_ObjectLink_);
  }
  OdeThreadScope ode_;
  ObjectModel box_ = make_builtin_object("box");
  std::vector<Pose> X_ObjectLink_;
};

TEST_F(ThirdPartyBarrettOverBox, HandCollidesAgreesWithContactsOnRandomPosturesWithHulls) {
  CollisionWorld world(*theirs_, box_);
  std::mt19937_64 random(5);
  std::vector<CollisionContact> contacts(256);
  std::size_t colliding = 0;
  for (int trial = 0; trial < 300; ++trial) {
    ASSERT_TRUE(random_posture(random));
    for (std::size_t link = 0; link < theirs_->link_count(); ++link) {
      const LinkMask mask = LinkMask{1} << link;
      const bool any_contact = world.contacts(X_ObjectLink_, mask, contacts) > 0;
      EXPECT_EQ(world.hand_collides(X_ObjectLink_, mask), any_contact)
          << "trial " << trial << " link " << theirs_->links()[link].name;
      colliding += any_contact ? 1 : 0;
    }
  }
  EXPECT_GT(colliding, 200u);
}

TEST_F(ThirdPartyBarrettOverBox, HullsCollideWhereverTheExactMeshesDo) {
  // A hull holds its mesh, so every exact (trimesh) collision is a hull
  // collision too; the converse fails only within the volume excess.
  CollisionWorld hulls(*theirs_, box_);
  CollisionWorldOptions exact_options;
  exact_options.mesh_links = MeshLinkCollision::exact_trimesh;
  CollisionWorld exact(*theirs_, box_, exact_options);
  std::mt19937_64 random(7);
  std::size_t exact_hits = 0;
  std::size_t hull_only = 0;
  for (int trial = 0; trial < 200; ++trial) {
    ASSERT_TRUE(random_posture(random));
    for (std::size_t link = 0; link < theirs_->link_count(); ++link) {
      const LinkMask mask = LinkMask{1} << link;
      const bool by_mesh = exact.hand_collides(X_ObjectLink_, mask);
      const bool by_hull = hulls.hand_collides(X_ObjectLink_, mask);
      if (by_mesh) {
        ++exact_hits;
        EXPECT_TRUE(by_hull) << "trial " << trial << " link " << theirs_->links()[link].name;
      } else if (by_hull) {
        ++hull_only;
      }
    }
  }
  EXPECT_GT(exact_hits, 100u);
  std::printf("random postures: %zu link collisions by the meshes, %zu more by the hulls only\n",
              exact_hits, hull_only);
}

TEST_F(ThirdPartyBarrettOverBox, HullQueriesAllocateNothingAfterWarmUp) {
  CollisionWorld world(*theirs_, box_);
  std::array<CollisionContact, 64> contacts{};
  std::mt19937_64 random(9);
  ASSERT_TRUE(random_posture(random));
  (void)world.hand_collides(X_ObjectLink_);
  (void)world.contacts(X_ObjectLink_, kAllLinks, contacts);
  std::vector<std::vector<Pose>> postures;
  for (int i = 0; i < 50; ++i) {
    ASSERT_TRUE(random_posture(random));
    postures.push_back(X_ObjectLink_);
  }
  const test_support::AllocationScope scope;
  std::size_t total = 0;
  for (const auto& X : postures) {
    total += world.hand_collides(X) ? 1 : 0;
    total += world.contacts(X, kAllLinks, contacts);
  }
  EXPECT_EQ(scope.allocations(), 0u);
  EXPECT_GT(total, 10u);
}

}  // namespace
}  // namespace planner::models
