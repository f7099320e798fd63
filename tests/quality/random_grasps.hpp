// Seeded generators of contact sets and wrench sets for the quality tests.
#pragma once

#include <random>
#include <vector>

#include "planner/quality/contact.hpp"

namespace quality_test {

using planner::Vector3;
using planner::quality::Contact;
using planner::quality::ContactType;
using planner::quality::Force;
using planner::quality::Wrench;
using planner::quality::WrenchFrame;

inline Vector3 random_unit(std::mt19937& random) {
  std::normal_distribution<double> gauss(0.0, 1.0);
  Vector3 v;
  do {
    v = Vector3(gauss(random), gauss(random), gauss(random));
  } while (v.norm() < 1e-6);
  return v.normalized();
}

// A point contact on a sphere of radius_m, pushing roughly inward (normal
// tilted by up to max_tilt_rad so grasps are not all trivially closed).
inline Contact random_sphere_contact(std::mt19937& random, double radius_m, double friction,
                                     double max_tilt_rad = 0.4) {
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  Contact contact;
  const Vector3 direction = random_unit(random);
  contact.position_m = radius_m * direction;
  const Vector3 tilt = random_unit(random);
  Vector3 normal = -direction + std::tan(max_tilt_rad * unit(random)) *
                                    (tilt - tilt.dot(direction) * direction).normalized();
  contact.normal = normal.normalized();
  contact.friction = friction;
  contact.type = ContactType::point;
  return contact;
}

inline std::vector<Wrench> wrenches_of(const std::vector<Contact>& contacts,
                                       const WrenchFrame& frame, int edges) {
  std::vector<Wrench> out;
  for (const Contact& contact : contacts) {
    const std::size_t begin = out.size();
    out.resize(begin + planner::quality::wrench_count(contact, edges));
    const std::size_t written = planner::quality::contact_wrenches(
        contact, frame, edges, std::span<Wrench>(out).subspan(begin));
    out.resize(begin + written);
  }
  return out;
}

inline std::vector<Force> forces_of(const std::vector<Contact>& contacts, int edges) {
  std::vector<Force> out;
  for (const Contact& contact : contacts) {
    const std::size_t begin = out.size();
    out.resize(begin + planner::quality::wrench_count(contact, edges));
    const std::size_t written =
        planner::quality::contact_forces(contact, edges, std::span<Force>(out).subspan(begin));
    out.resize(begin + written);
  }
  return out;
}

inline std::vector<Contact> random_grasp(std::mt19937& random, int contact_count, double friction) {
  std::vector<Contact> contacts;
  for (int i = 0; i < contact_count; ++i) {
    contacts.push_back(random_sphere_contact(random, 1.0, friction));
  }
  return contacts;
}

}  // namespace quality_test
