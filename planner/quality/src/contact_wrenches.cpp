// Friction-edge generation for each contact model (convention in contact.hpp).
#include <cmath>
#include <numbers>

#include "planner/quality/contact.hpp"

namespace planner::quality {

namespace {

constexpr double kUnitTolerance = 1e-6;

// Samples of the reference soft-finger ellipsoid per latitude
// (pi/2, pi/4, 0, -pi/4, -pi/2): 1 + 5 + 8 + 5 + 1 = 20 edges.
constexpr int kSoftLatitudeSamples[5] = {1, 5, 8, 5, 1};

Vector3 first_tangent(const Contact& contact) noexcept {
  const Vector3& n = contact.normal;
  Vector3 seed;
  if (contact.tangent.has_value()) {
    seed = *contact.tangent;
  } else {
    // Deterministic: the coordinate axis least aligned with n.
    seed = std::abs(n.x()) < 0.9 ? Vector3::UnitX() : Vector3::UnitY();
  }
  return (seed - seed.dot(n) * n).normalized();
}

// Calls emit(force, torsion_about_normal_m) for every edge of the contact.
template <class Emit>
void for_each_edge(const Contact& contact, int friction_edges, Emit&& emit) noexcept {
  const Vector3& n = contact.normal;
  const double mu = contact.friction;
  if (contact.type == ContactType::frictionless) {
    emit(n, 0.0);
    return;
  }
  const Vector3 t = first_tangent(contact);
  const Vector3 b = n.cross(t);
  if (contact.type == ContactType::soft_ellipsoid) {
    for (int band = 0; band < 5; ++band) {
      const double latitude = std::numbers::pi / 2 - band * std::numbers::pi / 4;
      const int samples = kSoftLatitudeSamples[band];
      for (int k = 0; k < samples; ++k) {
        const double longitude = 2.0 * std::numbers::pi * k / samples;
        const double e0 = std::cos(latitude) * std::cos(longitude);
        const double e1 = std::cos(latitude) * std::sin(longitude);
        const double e5 = contact.torsion_radius_m * std::sin(latitude);
        emit(n + mu * (e0 * t + e1 * b), mu * e5);
      }
    }
    return;
  }
  for (int k = 0; k < friction_edges; ++k) {
    const double angle = 2.0 * std::numbers::pi * k / friction_edges;
    const Vector3 force = n + mu * (std::cos(angle) * t + std::sin(angle) * b);
    if (contact.type == ContactType::soft_torsional) {
      emit(force, contact.torsional_friction_m);
      emit(force, -contact.torsional_friction_m);
    } else {
      emit(force, 0.0);
    }
  }
}

}  // namespace

std::size_t wrench_count(const Contact& contact, int friction_edges) noexcept {
  const auto edges = static_cast<std::size_t>(friction_edges > 0 ? friction_edges : 0);
  switch (contact.type) {
    case ContactType::frictionless:
      return 1;
    case ContactType::point:
      return edges;
    case ContactType::soft_ellipsoid:
      return kSoftEllipsoidEdges;
    case ContactType::soft_torsional:
      return 2 * edges;
  }
  return 0;
}

bool is_valid(const Contact& contact) noexcept {
  if (!contact.position_m.allFinite() || !contact.normal.allFinite()) {
    return false;
  }
  if (std::abs(contact.normal.norm() - 1.0) > kUnitTolerance) {
    return false;
  }
  if (contact.type == ContactType::frictionless) {
    return true;
  }
  if (!std::isfinite(contact.friction) || contact.friction < 0.0) {
    return false;
  }
  if (contact.tangent.has_value()) {
    const Vector3& t = *contact.tangent;
    if (!t.allFinite() || (t - t.dot(contact.normal) * contact.normal).norm() < kUnitTolerance) {
      return false;
    }
  }
  if (contact.type == ContactType::soft_ellipsoid &&
      !(std::isfinite(contact.torsion_radius_m) && contact.torsion_radius_m >= 0.0)) {
    return false;
  }
  if (contact.type == ContactType::soft_torsional &&
      !(std::isfinite(contact.torsional_friction_m) && contact.torsional_friction_m >= 0.0)) {
    return false;
  }
  return true;
}

std::size_t contact_wrenches(const Contact& contact, const WrenchFrame& frame, int friction_edges,
                             std::span<Wrench> out) noexcept {
  const std::size_t count = wrench_count(contact, friction_edges);
  if (!is_valid(contact) || count == 0 || count > out.size() || !(frame.torque_scale_m > 0.0) ||
      !frame.center_m.allFinite()) {
    return 0;
  }
  const Vector3 arm = contact.position_m - frame.center_m;
  const Vector3& n = contact.normal;
  std::size_t written = 0;
  for_each_edge(contact, friction_edges, [&](const Vector3& force, double torsion_m) {
    Wrench& w = out[written++];
    w.head<3>() = force;
    w.tail<3>() = (arm.cross(force) + torsion_m * n) / frame.torque_scale_m;
  });
  return written;
}

std::size_t contact_forces(const Contact& contact, int friction_edges,
                           std::span<Force> out) noexcept {
  const std::size_t count = wrench_count(contact, friction_edges);
  if (!is_valid(contact) || count == 0 || count > out.size()) {
    return 0;
  }
  std::size_t written = 0;
  for_each_edge(contact, friction_edges,
                [&](const Vector3& force, double /*torsion_m*/) { out[written++] = force; });
  return written;
}

double soft_torsion_radius_m(double normal_force_n, double youngs_modulus_pa,
                             double relative_radius1_m, double relative_radius2_m,
                             double mattress_height_m) noexcept {
  const double depth_m = std::sqrt(
      normal_force_n * mattress_height_m /
      (youngs_modulus_pa * std::numbers::pi * std::sqrt(relative_radius1_m * relative_radius2_m)));
  const double a_m = std::sqrt(2.0 * depth_m * relative_radius1_m);
  const double b_m = std::sqrt(2.0 * depth_m * relative_radius2_m);
  return 8.0 / 15.0 * std::sqrt(a_m * b_m);
}

}  // namespace planner::quality
