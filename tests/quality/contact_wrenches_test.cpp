// Contact models: edge convention, counts, torque scaling, friction table.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "planner/quality/contact.hpp"
#include "planner/quality/friction_table.hpp"

namespace {

using namespace planner::quality;
using planner::Vector3;

TEST(ContactWrenches, PointEdgesFollowTheIssueConvention) {
  Contact contact;
  contact.position_m = Vector3(0.0, 0.0, 0.1);
  contact.normal = Vector3(0.0, 0.0, -1.0);
  contact.tangent = Vector3(1.0, 0.0, 0.0);
  contact.friction = 0.5;
  const WrenchFrame frame{Vector3(0.0, 0.0, 0.0), 0.05};
  std::vector<Wrench> out(8);
  ASSERT_EQ(contact_wrenches(contact, frame, 8, out), 8u);
  const Vector3 n = contact.normal;
  const Vector3 t = *contact.tangent;
  const Vector3 b = n.cross(t);
  for (int k = 0; k < 8; ++k) {
    const double angle = 2.0 * std::numbers::pi * k / 8;
    const Vector3 f = n + 0.5 * (std::cos(angle) * t + std::sin(angle) * b);
    const Vector3 torque = contact.position_m.cross(f) / 0.05;
    EXPECT_LT((out[static_cast<std::size_t>(k)].head<3>() - f).norm(), 1e-15) << k;
    EXPECT_LT((out[static_cast<std::size_t>(k)].tail<3>() - torque).norm(), 1e-14) << k;
    // Unit normal component, no re-normalisation.
    EXPECT_NEAR(out[static_cast<std::size_t>(k)].head<3>().dot(n), 1.0, 1e-15);
  }
}

TEST(ContactWrenches, FrictionlessGivesTheSingleNormalWrench) {
  Contact contact;
  contact.type = ContactType::frictionless;
  contact.position_m = Vector3(0.2, 0.0, 0.0);
  contact.normal = Vector3(0.0, 1.0, 0.0);
  const WrenchFrame frame{Vector3(0.1, 0.0, 0.0), 0.1};
  std::vector<Wrench> out(8);
  ASSERT_EQ(contact_wrenches(contact, frame, 8, out), 1u);
  // (p - c) x n = (0.1, 0, 0) x (0, 1, 0) = (0, 0, 0.1); / 0.1 -> (0, 0, 1).
  Wrench expected;
  expected << 0, 1, 0, 0, 0, 1;
  EXPECT_LT((out[0] - expected).norm(), 1e-15);
}

TEST(ContactWrenches, SoftEllipsoidHasTwentyEdgesWithTorsionUpToMuEt) {
  Contact contact;
  contact.type = ContactType::soft_ellipsoid;
  contact.normal = Vector3::UnitZ();
  contact.friction = 0.4;
  contact.torsion_radius_m = 0.01;
  std::vector<Wrench> out(20);
  ASSERT_EQ(contact_wrenches(contact, WrenchFrame{Vector3::Zero(), 1.0}, 8, out), 20u);
  double max_torsion = 0.0;
  for (const Wrench& w : out) {
    // Tangential force and torsion lie on the ellipsoid (mu, mu, mu e_t).
    const double ft = w.segment<2>(0).norm() / 0.4;
    const double tz = w[5] / (0.4 * 0.01);
    EXPECT_NEAR(ft * ft + tz * tz, 1.0, 1e-12);
    max_torsion = std::max(max_torsion, std::abs(w[5]));
  }
  EXPECT_NEAR(max_torsion, 0.4 * 0.01, 1e-15);
}

TEST(ContactWrenches, SoftTorsionalDoublesTheEdgesWithPlusMinusGamma) {
  Contact contact;
  contact.type = ContactType::soft_torsional;
  contact.normal = Vector3::UnitZ();
  contact.friction = 0.4;
  contact.torsional_friction_m = 0.02;
  std::vector<Wrench> out(16);
  ASSERT_EQ(contact_wrenches(contact, WrenchFrame{Vector3::Zero(), 0.5}, 8, out), 16u);
  EXPECT_NEAR(out[0][5], 0.02 / 0.5, 1e-15);
  EXPECT_NEAR(out[1][5], -0.02 / 0.5, 1e-15);
}

TEST(ContactWrenches, InvalidNormalsGiveNoWrenches) {
  Contact contact;
  std::vector<Wrench> out(8);
  contact.normal = Vector3::Zero();
  EXPECT_EQ(contact_wrenches(contact, WrenchFrame{}, 8, out), 0u);
  contact.normal = Vector3(std::nan(""), 0.0, 1.0);
  EXPECT_EQ(contact_wrenches(contact, WrenchFrame{}, 8, out), 0u);
  contact.normal = Vector3::UnitZ();
  contact.friction = -0.1;
  EXPECT_EQ(contact_wrenches(contact, WrenchFrame{}, 8, out), 0u);
  contact.friction = 0.5;
  contact.tangent = Vector3::UnitZ();  // parallel to the normal
  EXPECT_EQ(contact_wrenches(contact, WrenchFrame{}, 8, out), 0u);
}

TEST(ContactWrenches, TooSmallOutputWritesNothing) {
  Contact contact;
  contact.friction = 0.5;
  std::vector<Wrench> out(7);
  EXPECT_EQ(contact_wrenches(contact, WrenchFrame{}, 8, out), 0u);
}

TEST(ContactWrenches, ForcesMatchTheWrenchForceParts) {
  Contact contact;
  contact.position_m = Vector3(0.3, -0.2, 0.1);
  contact.normal = Vector3(1.0, 2.0, -2.0).normalized();
  contact.friction = 0.7;
  std::vector<Wrench> wrenches(8);
  std::vector<Force> forces(8);
  ASSERT_EQ(contact_wrenches(contact, WrenchFrame{}, 8, wrenches), 8u);
  ASSERT_EQ(contact_forces(contact, 8, forces), 8u);
  for (std::size_t k = 0; k < 8; ++k) {
    EXPECT_EQ(forces[k], wrenches[k].head<3>());
  }
}

TEST(SoftTorsionRadius, MatchesTheReferenceFormula) {
  // N = 5 N, E = 1 MPa, r1 = r2 = 20 mm, h = 3 mm:
  // delta = sqrt(5 * 3e-3 / (1e6 * pi * 0.02)) = 4.8860e-4 m,
  // a = b = sqrt(2 * delta * 0.02) = 4.4209e-3 m, e_t = 8/15 * a = 2.3578e-3 m.
  const double delta = std::sqrt(5.0 * 3e-3 / (1e6 * std::numbers::pi * 0.02));
  const double a = std::sqrt(2.0 * delta * 0.02);
  EXPECT_NEAR(soft_torsion_radius_m(5.0, 1e6, 0.02, 0.02), 8.0 / 15.0 * a, 1e-15);
  EXPECT_NEAR(soft_torsion_radius_m(5.0, 1e6, 0.02, 0.02), 2.3578e-3, 1e-7);
}

TEST(FrictionTable, ReferenceValues) {
  EXPECT_EQ(friction_coefficient(Material::glass, Material::glass), 0.2);
  EXPECT_EQ(friction_coefficient(Material::metal, Material::glass), 0.2);
  EXPECT_EQ(friction_coefficient(Material::plastic, Material::plastic), 0.3);
  EXPECT_EQ(friction_coefficient(Material::wood, Material::wood), 0.4);
  for (const Material m : {Material::glass, Material::metal, Material::plastic, Material::wood}) {
    EXPECT_EQ(friction_coefficient(Material::rubber, m), 1.0);
    EXPECT_EQ(friction_coefficient(m, Material::rubber), 1.0);
  }
  EXPECT_EQ(friction_coefficient(Material::rubber, Material::stone), 1.5);
  EXPECT_EQ(friction_coefficient(Material::rubber, Material::rubber), 2.0);
  EXPECT_FALSE(friction_coefficient(Material::stone, Material::glass).has_value());
  EXPECT_EQ(parse_material("wood"), Material::wood);
  EXPECT_FALSE(parse_material("cheese").has_value());
}

}  // namespace
