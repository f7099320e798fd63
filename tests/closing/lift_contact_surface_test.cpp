// Lift-test contact surfaces: spin friction exactly where the hand's
// virtual contacts are soft (Barrett: palm and phalanx faces, not the hard
// fingertips), mu * torsion radius, and none when switched off.
#include "planner/closing/lift_contact_surface.hpp"

#include <gtest/gtest.h>

#include "planner/models/hand_loader.hpp"

namespace {

using planner::closing::GraspContactModel;
using planner::closing::lift_contact_surface;
using planner::closing::LiftTestConfig;

TEST(LiftContactSurface, SpinFrictionOnSoftRegionsOnly) {
  const planner::models::HandModel hand = planner::models::load_hand("barrett");
  const LiftTestConfig config;
  const GraspContactModel model(hand, config.contacts);
  ASSERT_GT(model.soft_torsion_radius_m(), 0.0);
  std::size_t soft_seen = 0;
  std::size_t hard_seen = 0;
  for (const planner::models::VirtualContact& contact : hand.virtual_contacts()) {
    const auto link = static_cast<std::size_t>(contact.link);
    const dSurfaceParameters surface =
        lift_contact_surface(model, config, link, contact.position_m);
    EXPECT_DOUBLE_EQ(surface.mu, model.link_friction(link));
    EXPECT_DOUBLE_EQ(surface.soft_erp, config.contact_erp);
    EXPECT_DOUBLE_EQ(surface.soft_cfm, config.contact_cfm);
    const bool spins = (surface.mode & dContactRolling) != 0;
    EXPECT_EQ(spins, contact.soft) << "virtual contact on link " << link;
    if (contact.soft) {
      ++soft_seen;
      // ODE takes rhoN (and mu2) only in axis-dependent mode.
      EXPECT_NE(surface.mode & dContactAxisDep, 0);
      EXPECT_DOUBLE_EQ(surface.mu2, surface.mu);
      EXPECT_DOUBLE_EQ(surface.rhoN, surface.mu * model.soft_torsion_radius_m());
      EXPECT_DOUBLE_EQ(surface.rho, 0.0);
      EXPECT_DOUBLE_EQ(surface.rho2, 0.0);
    } else {
      ++hard_seen;
    }
  }
  // 4 palm + 12 phalanx contacts soft, 3 fingertips hard (barrett.yaml).
  EXPECT_EQ(soft_seen, 16u);
  EXPECT_EQ(hard_seen, 3u);
}

TEST(LiftContactSurface, SwitchedOffGivesPlainCoulombContacts) {
  const planner::models::HandModel hand = planner::models::load_hand("barrett");
  LiftTestConfig config;
  config.soft_contact_spin_friction = false;
  const GraspContactModel model(hand, config.contacts);
  for (const planner::models::VirtualContact& contact : hand.virtual_contacts()) {
    const dSurfaceParameters surface = lift_contact_surface(
        model, config, static_cast<std::size_t>(contact.link), contact.position_m);
    EXPECT_EQ(surface.mode & dContactRolling, 0);
  }
}

}  // namespace
