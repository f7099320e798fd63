// ODE contacts to quality contacts (see grasp_contacts.hpp).
#include "planner/closing/grasp_contacts.hpp"

#include <algorithm>
#include <limits>
#include <stdexcept>
#include <string>

namespace planner::closing {

namespace {

quality::Material material_or_throw(const std::string& name, const std::string& hand) {
  const auto material = quality::parse_material(name);
  if (!material) {
    throw std::invalid_argument("hand '" + hand + "': unknown material '" + name + "'");
  }
  return *material;
}

}  // namespace

GraspContactModel::GraspContactModel(const models::HandModel& hand,
                                     const ContactModelConfig& config)
    : config_(config), hand_(hand), link_friction_(hand.link_count(), 0.0) {
  const auto& description = hand.description();
  const quality::Material palm = material_or_throw(description.palm_material, hand.name());
  const quality::Material tip = material_or_throw(description.fingertip_material, hand.name());
  std::vector<std::uint8_t> is_tip(hand.link_count(), 0);
  for (const models::Fingertip& fingertip : hand.fingertips()) {
    is_tip[static_cast<std::size_t>(fingertip.link)] = 1;
  }
  for (std::size_t link = 0; link < hand.link_count(); ++link) {
    const quality::Material material = is_tip[link] != 0 ? tip : palm;
    const auto mu = quality::friction_coefficient(material, config.object_material);
    if (!mu) {
      throw std::invalid_argument("no friction coefficient for " +
                                  std::string(quality::to_string(material)) + " on " +
                                  std::string(quality::to_string(config.object_material)) +
                                  " (hand '" + hand.name() + "')");
    }
    link_friction_[link] = *mu;
  }
  torsion_radius_m_ =
      quality::soft_torsion_radius_m(config.soft_normal_force_n, config.soft_youngs_modulus_pa,
                                     config.soft_relative_radius_m, config.soft_relative_radius_m);
}

bool GraspContactModel::is_soft(std::size_t link, const Vector3& p_Link) const noexcept {
  double nearest_m = std::numeric_limits<double>::infinity();
  bool soft = false;
  for (const models::VirtualContact& contact : hand_.virtual_contacts()) {
    if (static_cast<std::size_t>(contact.link) != link) {
      continue;
    }
    const double distance_m = (contact.position_m - p_Link).norm();
    if (distance_m < nearest_m) {
      nearest_m = distance_m;
      soft = contact.soft;
    }
  }
  return soft;
}

std::size_t GraspContactModel::convert(std::span<const models::CollisionContact> raw,
                                       std::span<const Pose> X_ObjectLink,
                                       std::span<quality::Contact> out,
                                       std::span<ContactRecord> records) const noexcept {
  const std::size_t capacity = std::min(out.size(), records.size());
  std::size_t count = 0;
  for (const models::CollisionContact& contact : raw) {
    if (contact.other != models::CollisionContact::Other::object || contact.link < 0) {
      continue;  // the table and other fingers cannot hold the object up
    }
    const Vector3 normal_into_object = -contact.normal;
    bool duplicate = false;
    for (std::size_t i = 0; i < count && !duplicate; ++i) {
      duplicate = records[i].link == contact.link &&
                  (out[i].position_m - contact.position_m).norm() < config_.merge_distance_m &&
                  out[i].normal.dot(normal_into_object) > config_.merge_normal_cos;
    }
    if (duplicate || count == capacity) {
      continue;
    }
    const auto link = static_cast<std::size_t>(contact.link);
    const bool soft = is_soft(link, X_ObjectLink[link].inverse() * contact.position_m);
    quality::Contact& q = out[count];
    q = quality::Contact{};
    q.position_m = contact.position_m;
    q.normal = normal_into_object;
    q.friction = link_friction_[link];
    q.type = soft ? quality::ContactType::soft_ellipsoid : quality::ContactType::point;
    q.torsion_radius_m = soft ? torsion_radius_m_ : 0.0;
    ContactRecord& record = records[count];
    record.position_m = contact.position_m;
    record.normal = normal_into_object;
    record.link = contact.link;
    record.penetration_m = contact.depth_m;
    record.friction = q.friction;
    record.soft = soft;
    ++count;
  }
  return count;
}

}  // namespace planner::closing
