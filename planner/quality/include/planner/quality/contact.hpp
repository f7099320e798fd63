// Contact models and their wrenches about the object's centre of mass.
//
// Convention (issue 4): `normal` is the unit direction in which the finger
// pushes on the object. Friction edge k of m is
//   f_k = n + mu (cos(2 pi k/m) t + sin(2 pi k/m) (n x t)),
// t the first-edge tangent; its wrench is (f_k, (p - c) x f_k / torque_scale_m).
// Wrenches are used as built (unit normal component, no re-normalisation).
#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <optional>
#include <span>

#include "planner/core/pose.hpp"

namespace planner::quality {

using Wrench = Eigen::Matrix<double, 6, 1>;  // (force, torque / torque_scale_m)
using Force = Eigen::Matrix<double, 3, 1>;

enum class ContactType {
  frictionless,    // one wrench: f = n
  point,           // Coulomb cone with friction_edges edges
  soft_ellipsoid,  // reference soft finger: 20 edges on the ellipsoid (1, 1, e_t)
  soft_torsional,  // cone edges x {+gamma, -gamma} torsion about n
};

struct Contact {
  Vector3 position_m = Vector3::Zero();
  Vector3 normal = Vector3::UnitZ();  // unit, into the object
  ContactType type = ContactType::point;
  double friction = 0.0;  // Coulomb mu (dimensionless)
  // Direction of the first friction edge; any deterministic choice if absent.
  std::optional<Vector3> tangent;
  // soft_ellipsoid: e_t, the torsional semi-axis (m), see soft_torsion_radius_m().
  double torsion_radius_m = 0.0;
  // soft_torsional: max |torsion| per unit normal force (m).
  double torsional_friction_m = 0.0;
};

// Where wrenches are taken about and how torque is made commensurate with
// force (default in the planner: the object's max radius).
struct WrenchFrame {
  Vector3 center_m = Vector3::Zero();
  double torque_scale_m = 1.0;
};

inline constexpr int kDefaultFrictionEdges = 8;
inline constexpr int kSoftEllipsoidEdges = 20;

// How many wrenches contact_wrenches() writes for this contact.
std::size_t wrench_count(const Contact& contact, int friction_edges) noexcept;

// True if the contact can produce wrenches: finite position, unit normal
// (within 1e-6), finite non-negative friction, tangent not parallel to n.
bool is_valid(const Contact& contact) noexcept;

// Writes the contact's wrenches into `out` and returns how many; returns 0
// (writing nothing) when the contact is invalid or `out` is too small.
// \note real-time safe: no allocation.
std::size_t contact_wrenches(const Contact& contact, const WrenchFrame& frame, int friction_edges,
                             std::span<Wrench> out) noexcept;

// The force parts only: the 3-D force-space GWS of the stage-1 potential
// quality. Same edges as contact_wrenches(). \note real-time safe.
std::size_t contact_forces(const Contact& contact, int friction_edges,
                           std::span<Force> out) noexcept;

// e_t of the reference soft-finger model (Hertz-like patch on a mattress):
// delta = sqrt(N h / (E pi sqrt(r1 r2))), a = sqrt(2 delta r1),
// b = sqrt(2 delta r2), e_t = (8/15) sqrt(a b). SI units throughout.
double soft_torsion_radius_m(double normal_force_n, double youngs_modulus_pa,
                             double relative_radius1_m, double relative_radius2_m,
                             double mattress_height_m = 3e-3) noexcept;

}  // namespace planner::quality
