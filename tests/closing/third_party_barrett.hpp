// The third-party BH8-282 (Robotnik's URDF with Collada meshes,
// ../shared/models, read in place) made ready to close like our Barrett, so
// the two can close from the same pre-grasps: our four DOFs in our order
// (spread, f1, f2, f3; breakaway fingers, their distal coupling 0.344),
// our materials, finger drive and ignored palm-proximal pairs, and their
// approach frame, fingertips and virtual contacts carried over from ours
// through the rigid fit of their base frame to ours (their three
// proximal-joint origins onto ours at the open posture, as
// tests/models/third_party_urdf_test). For tests and benchmarks.
#pragma once

#include <Eigen/Geometry>
#include <array>
#include <filesystem>
#include <string>
#include <utility>

#include "planner/models/hand_loader.hpp"
#include "planner/models/hand_model.hpp"

namespace third_party {

inline std::string shared_models_dir() {
  return std::string(HAND_SHARED_DIR) + "/models";
}
inline std::string bh282_urdf() {
  return shared_models_dir() + "/barrett_hand_description/urdf/bh282.urdf";
}
inline bool bh282_available() {
  return std::filesystem::exists(bh282_urdf());
}

struct AlignedHand {
  planner::models::HandModel hand;
  planner::Pose X_OursTheirs;  // their hand frame in ours

  // Our pre-grasp's hand pose as theirs (the DOF values carry over as they are).
  planner::Pose X_ObjectTheirs(const planner::Pose& X_ObjectOurs) const {
    return X_ObjectOurs * X_OursTheirs;
  }
};

inline AlignedHand make_bh282_like(const planner::models::HandModel& ours) {
  using planner::Pose;
  using planner::Vector3;
  using planner::models::Dof;
  using planner::models::HandDescription;
  using planner::models::HandModel;
  const HandModel bare =
      planner::models::load_hand(bh282_urdf(), planner::models::PackagePath({shared_models_dir()}));
  HandDescription d = bare.description();
  const auto link = [&](const char* name) { return bare.link_index(name); };
  const auto joint = [&](const char* name) { return bare.joint_index(name); };

  // Their link for each of ours, for carrying points over.
  const std::array<std::pair<const char*, const char*>, 7> links = {{
      {"palm", "bh_base_link"},
      {"f1_proximal", "bh_finger_12_link"},
      {"f1_distal", "bh_finger_13_link"},
      {"f2_proximal", "bh_finger_22_link"},
      {"f2_distal", "bh_finger_23_link"},
      {"f3_proximal", "bh_finger_32_link"},
      {"f3_distal", "bh_finger_33_link"},
  }};

  // Fit at the open posture (every DOF 0 in both).
  std::vector<Pose> X_TheirLink(bare.link_count());
  std::vector<Pose> X_OurLink(ours.link_count());
  const std::vector<double> their_zero(bare.dof_count(), 0.0);
  const std::vector<double> our_zero(ours.dof_count(), 0.0);
  bare.forward_kinematics(their_zero, Pose::Identity(), X_TheirLink);
  ours.forward_kinematics(our_zero, Pose::Identity(), X_OurLink);
  Eigen::Matrix3d their_points;
  Eigen::Matrix3d our_points;
  for (int f = 0; f < 3; ++f) {
    const auto& [our_name, their_name] = links[static_cast<std::size_t>(1 + 2 * f)];
    their_points.col(f) = X_TheirLink[static_cast<std::size_t>(link(their_name))].translation();
    our_points.col(f) =
        X_OurLink[static_cast<std::size_t>(ours.link_index(our_name))].translation();
  }
  const Pose X_OursTheirs(Eigen::umeyama(their_points, our_points, false));
  // Our link frame -> the matching link frame of theirs, at the open posture.
  const auto X_TheirOur = [&](int our_link) {
    for (const auto& [our_name, their_name] : links) {
      if (ours.link_index(our_name) == our_link) {
        const Pose X_OursTheirLink =
            X_OursTheirs * X_TheirLink[static_cast<std::size_t>(link(their_name))];
        return std::pair{link(their_name), Pose(X_OursTheirLink.inverse() *
                                                X_OurLink[static_cast<std::size_t>(our_link)])};
      }
    }
    return std::pair{-1, Pose::Identity()};
  };

  d.name = "bh282_aligned";
  d.dofs.clear();
  const double distal = 0.3442622950819672;  // their URDF's mimic multiplier
  Dof spread;
  spread.name = "spread";
  spread.upper = 3.1416;
  spread.joints = {{joint("bh_j11_joint"), 1.0, 0.0, false, 1.0},
                   {joint("bh_j21_joint"), 1.0, 0.0, false, 1.0}};
  d.dofs.push_back(spread);
  const std::array<std::pair<const char*, const char*>, 3> fingers = {
      {{"bh_j12_joint", "bh_j13_joint"},
       {"bh_j22_joint", "bh_j23_joint"},
       {"bh_j32_joint", "bh_j33_joint"}}};
  for (std::size_t f = 0; f < 3; ++f) {
    Dof finger;
    finger.name = "f" + std::to_string(f + 1);
    finger.type = Dof::Type::breakaway;
    finger.upper = 2.44;
    finger.closing_velocity_per_s = ours.dofs()[f + 1].closing_velocity_per_s;
    finger.joints = {{joint(fingers[f].first), 1.0, 0.0, true, 1.0},
                     {joint(fingers[f].second), distal, 0.0, false, 4.0 / 3.0}};
    d.dofs.push_back(finger);
  }
  d.palm_link = link("bh_base_link");
  d.X_HandApproach = X_OursTheirs.inverse() * ours.X_HandApproach();
  d.palm_material = ours.description().palm_material;
  d.fingertip_material = ours.description().fingertip_material;
  d.finger_drive = ours.finger_drive();
  d.fingertips.clear();
  for (const auto& tip : ours.fingertips()) {
    const auto [their_link, X] = X_TheirOur(tip.link);
    d.fingertips.push_back({their_link, X * tip.point_m});
  }
  d.virtual_contacts.clear();
  for (const auto& contact : ours.virtual_contacts()) {
    const auto [their_link, X] = X_TheirOur(contact.link);
    auto carried = contact;
    carried.link = their_link;
    carried.position_m = X * contact.position_m;
    carried.normal = X.linear() * contact.normal;
    d.virtual_contacts.push_back(carried);
  }
  // As ours: the proximal links hinge on the palm's edge.
  std::erase_if(d.self_collision_pairs, [&](const std::pair<int, int>& pair) {
    const int palm = link("bh_base_link");
    for (const char* proximal : {"bh_finger_12_link", "bh_finger_22_link", "bh_finger_32_link"}) {
      if ((pair.first == palm && pair.second == link(proximal)) ||
          (pair.second == palm && pair.first == link(proximal))) {
        return true;
      }
    }
    return false;
  });
  return {HandModel(std::move(d)), X_OursTheirs};
}

}  // namespace third_party
