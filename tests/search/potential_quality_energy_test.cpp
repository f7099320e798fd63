// The guided potential-quality energy on the Barrett hand and an 8 cm
// sphere: positive far away, negative for a pre-grasp closed to just before
// contact, and its distance factor falls from 2 at contact to 0 at 50 mm.
#include "planner/search/potential_quality_energy.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "barrett_scene.hpp"
#include "planner/models/collision_world.hpp"
#include "planner/models/ode_thread.hpp"
#include "planner/models/primitives.hpp"
#include "planner/search/hand_legality.hpp"

namespace planner::search {
namespace {

constexpr double kSphereRadius_m = 0.04;

// Loading the hand and building the distance field take about a second:
// once per suite.
struct SharedScene {
  models::HandModel hand = models::load_hand("barrett");
  models::ObjectModel sphere = models::make_object("sphere", models::make_sphere(kSphereRadius_m));
  models::SignedDistanceField field{sphere.mesh};
};

class BarrettOverSphere : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { scene_ = new SharedScene(); }
  static void TearDownTestSuite() {
    delete scene_;
    scene_ = nullptr;
  }
  static SharedScene* scene_;

  models::OdeThreadScope ode;
  const models::HandModel& hand = scene_->hand;
  const models::ObjectModel& sphere = scene_->sphere;
  const models::SignedDistanceField& field = scene_->field;
  models::CollisionWorld world{hand, sphere};
  PosedHand posed{hand};
  HandLegality legality{posed, world, field, sphere};
  PotentialQualityEnergy energy{posed, field, sphere};
  SearchState state;
  Pose X_ObjectHand = Pose::Identity();
  std::uint64_t placement_id = 0;

  HandPlacement placement(double spread_amplitude, double close_amplitude, const Pose& X) {
    state.values[0] = spread_amplitude;
    state.values[1] = close_amplitude;
    X_ObjectHand = X;
    return {++placement_id, state, std::span<const double>(state.values.data(), 2), X_ObjectHand};
  }

  // Palm 20 mm above the top of the sphere (the knuckles stand 15.5 mm
  // proud), fingers closed in 0.05 steps while the hand stays legal: the
  // pre-grasp an auto-grasp would stop just before.
  double close_until_contact(const Pose& X) {
    double last_legal = -1.3;
    for (double amplitude = -1.3; amplitude < 2.8; amplitude += 0.05) {
      if (!legality.is_legal(placement(0.0, amplitude, X))) {
        break;
      }
      last_legal = amplitude;
    }
    return last_legal;
  }
};

SharedScene* BarrettOverSphere::scene_ = nullptr;

TEST_F(BarrettOverSphere, EnergyIsPositiveFarFromTheObject) {
  const Pose far = search_test::hand_facing_down(Vector3(0, 0, 0.5));
  ASSERT_TRUE(legality.is_legal(placement(0.0, 0.0, far)));
  EXPECT_GT(energy.energy(placement(0.0, 0.0, far)), 0.0);
  EXPECT_FALSE(energy.last().potential_closure);
  EXPECT_EQ(energy.last().active_contacts, 0u);
  // About 460 mm from every contact, plus the normal term.
  EXPECT_GT(energy.last().contact_energy, 400.0);

  PotentialQualityConfig pure;
  pure.guided = false;
  PotentialQualityEnergy unguided(posed, field, sphere, pure);
  EXPECT_EQ(unguided.energy(placement(0.0, 0.0, far)), 1.0);
}

TEST_F(BarrettOverSphere, EnergyIsNegativeForAPreGraspClosedToJustBeforeContact) {
  const Pose above = search_test::hand_facing_down(Vector3(0, 0, kSphereRadius_m + 0.02));
  const double amplitude = close_until_contact(above);
  ASSERT_GT(amplitude, 0.0) << "the fingers should close well past the origin posture";
  const double value = energy.energy(placement(0.0, amplitude, above));
  EXPECT_LT(value, -0.1);
  EXPECT_TRUE(energy.last().potential_closure);
  EXPECT_GE(energy.last().active_contacts, 10u);
  EXPECT_DOUBLE_EQ(value, -energy.last().epsilon);

  // The same hand with the fingers wide open has no potential closure.
  EXPECT_GT(energy.energy(placement(0.0, -1.3, above)), 0.0);
}

TEST_F(BarrettOverSphere, TheSixDimensionalOptionAlsoRatesThePreGrasp) {
  const Pose above = search_test::hand_facing_down(Vector3(0, 0, kSphereRadius_m + 0.02));
  const double amplitude = close_until_contact(above);
  PotentialQualityConfig wrench_space;
  wrench_space.space = PotentialQualitySpace::wrench_6d;
  PotentialQualityEnergy six_d(posed, field, sphere, wrench_space);
  const double value = six_d.energy(placement(0.0, amplitude, above));
  EXPECT_EQ(six_d.solver_failures(), 0u);
  EXPECT_TRUE(six_d.last().potential_closure);
  EXPECT_LT(value, 0.0);
  // The 6-D ball must also fit in the force directions, so it is no larger.
  EXPECT_LE(six_d.last().epsilon, energy.energy(placement(0.0, amplitude, above)) * -1.0 + 1e-9);
}

TEST_F(BarrettOverSphere, DistanceFactorFallsFromTwoAtContactToZeroAtFiftyMillimetres) {
  EXPECT_DOUBLE_EQ(energy.distance_factor(0.0, 1.0), 2.0);
  EXPECT_NEAR(energy.distance_factor(0.025, 1.0), 1.0, 1e-12);
  EXPECT_NEAR(energy.distance_factor(0.050, 1.0), 0.0, 1e-12);
  EXPECT_EQ(energy.distance_factor(0.051, 1.0), 0.0);
  EXPECT_EQ(energy.distance_factor(0.010, 0.69), 0.0);  // facing away by more than ~45.6 deg
  // Slightly inside (rounding on a legal hand) counts like as far outside.
  EXPECT_DOUBLE_EQ(energy.distance_factor(-0.002, 1.0), energy.distance_factor(0.002, 1.0));
  double previous = 2.0;
  for (double d = 0.0; d <= 0.05; d += 0.001) {
    const double factor = energy.distance_factor(d, 0.9);
    EXPECT_LE(factor, previous + 1e-15);
    previous = factor;
  }
}

TEST_F(BarrettOverSphere, EnergyFallsMonotonicallyAsTheDistanceFactorsGrow) {
  // A longer fall-off D raises every contact's factor cos(pi d / D) + 1 (and
  // activates more contacts); each scaled cone then contains the smaller
  // one, so epsilon cannot shrink and the energy cannot rise.
  const Pose above = search_test::hand_facing_down(Vector3(0, 0, kSphereRadius_m + 0.02));
  const double amplitude = close_until_contact(above);
  double previous = std::numeric_limits<double>::infinity();
  int closed = 0;
  for (double falloff_m = 0.02; falloff_m <= 0.1; falloff_m += 0.005) {
    PotentialQualityConfig config;
    config.falloff_distance_m = falloff_m;
    PotentialQualityEnergy scaled(posed, field, sphere, config);
    const double value = scaled.energy(placement(0.0, amplitude, above));
    if (scaled.last().potential_closure) {
      ++closed;
      EXPECT_LE(value, previous + 1e-9) << "fall-off " << falloff_m;
      previous = value;
    }
  }
  EXPECT_GE(closed, 10);
}

TEST_F(BarrettOverSphere, ContactEnergyGrowsAsTheOpenHandBacksAway) {
  double previous = 0.0;
  for (double height_m = 0.06; height_m <= 0.3; height_m += 0.01) {
    const Pose X = search_test::hand_facing_down(Vector3(0, 0, kSphereRadius_m + height_m));
    const double value = energy.energy(placement(0.0, -1.3, X));
    EXPECT_FALSE(energy.last().potential_closure);
    EXPECT_GT(value, previous) << "palm " << height_m << " m above the sphere";
    previous = value;
  }
}

}  // namespace
}  // namespace planner::search
