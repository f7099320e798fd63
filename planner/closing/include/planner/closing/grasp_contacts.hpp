// From ODE contacts at the closed posture to the contacts the quality
// metric takes: hand-object contacts only, near-duplicates merged, friction
// from the material pair, and the soft-finger model where the hand says so
// (the virtual contact nearest the contact on its link is marked soft).
#pragma once

#include <cstddef>
#include <span>
#include <vector>

#include "planner/models/collision_world.hpp"
#include "planner/models/hand_model.hpp"
#include "planner/quality/contact.hpp"
#include "planner/quality/friction_table.hpp"

namespace planner::closing {

// One hand-object contact as reported (object frame).
struct ContactRecord {
  Vector3 position_m = Vector3::Zero();
  Vector3 normal = Vector3::UnitZ();  // unit, pointing into the object
  int link = -1;
  double penetration_m = 0.0;
  double friction = 0.0;
  bool soft = false;
};

struct ContactModelConfig {
  quality::Material object_material = quality::Material::plastic;
  // Contacts on one link closer than this (and with similar normals) are one.
  double merge_distance_m = 0.003;
  double merge_normal_cos = 0.95;
  // Soft-finger patch (reference model, graspit-planner.md §4): normal force
  // and the fingertip's Young's modulus (rubber, about 1 MPa; an assumption,
  // the reference takes it from body files) and radii of curvature (the
  // reference's 20 mm fallback).
  double soft_normal_force_n = 5.0;
  double soft_youngs_modulus_pa = 1.0e6;
  double soft_relative_radius_m = 0.020;
};

class GraspContactModel {
 public:
  // Throws std::invalid_argument when a hand material is unknown or the
  // reference gives no friction for a material pair the hand can make.
  GraspContactModel(const models::HandModel& hand, const ContactModelConfig& config);

  // Writes up to `out.size()` quality contacts (and the matching records)
  // from `raw`; returns how many. Positions and normals stay in the object
  // frame; the quality normal points into the object.
  // \note allocation-free.
  std::size_t convert(std::span<const models::CollisionContact> raw,
                      std::span<const Pose> X_ObjectLink, std::span<quality::Contact> out,
                      std::span<ContactRecord> records) const noexcept;

  double link_friction(std::size_t link) const noexcept { return link_friction_[link]; }
  // Whether a contact at p_Link on `link` uses the soft-finger model.
  bool is_soft(std::size_t link, const Vector3& p_Link) const noexcept;
  double soft_torsion_radius_m() const noexcept { return torsion_radius_m_; }

 private:
  ContactModelConfig config_;
  const models::HandModel& hand_;
  std::vector<double> link_friction_;
  double torsion_radius_m_ = 0.0;
};

}  // namespace planner::closing
