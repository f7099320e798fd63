// The lift test's hand and object models (issue 15): the finger drive comes
// from the hand description (a self-locking hand holds a heavy object that a
// backdrivable one with the same weak torque drops), the mass from the density and the mesh
// volume, the 10 mm limit is the one applied, and gravity starts after a
// squeeze without gravity.
#include <gtest/gtest.h>

#include <cmath>

#include "closed_cylinder_grasp.hpp"
#include "planner/closing/lift_test.hpp"

namespace {

using namespace closing_test;
using planner::closing::LiftTest;
using planner::closing::LiftTestConfig;
using planner::closing::LiftTestResult;
using planner::models::FingerDrive;
using planner::models::HandDescription;
using planner::models::HandModel;

// The Barrett with another finger drive.
HandModel barrett_with_drive(const HandModel& barrett, FingerDrive::Type type, double torque_nm) {
  HandDescription description = barrett.description();
  description.finger_drive.type = type;
  description.finger_drive.joint_torque_nm = torque_nm;
  return HandModel(description);
}

// 0.6 kg. (At 1 kg the self-locking hold passed on x86-64 but slid 10.07 mm
// under qemu-aarch64, whose closing ends a little differently: a verdict on
// the limit, not a property of the drive.)
constexpr double kHeavy_kg = 0.6;
LiftTestConfig heavy(const EnvelopingGrasp& grasp) {
  LiftTestConfig config;
  config.object_density_kg_per_m3 = kHeavy_kg / grasp.rig.object.mass.volume_m3;
  return config;
}

TEST(LiftDrive, ObjectMassIsDensityTimesMeshVolume) {
  const EnvelopingGrasp grasp;
  const double volume_m3 = grasp.rig.object.mass.volume_m3;
  const LiftTest own(grasp.rig.hand, grasp.rig.object, LiftTestConfig{});
  EXPECT_DOUBLE_EQ(own.object_mass_kg(), grasp.rig.object.density_kg_per_m3 * volume_m3);
  LiftTestConfig config;
  config.object_density_kg_per_m3 = 2.0 * grasp.rig.object.density_kg_per_m3;
  LiftTest twice(grasp.rig.hand, grasp.rig.object, config);
  EXPECT_DOUBLE_EQ(twice.object_mass_kg(), 2.0 * own.object_mass_kg());
  config.duration_per_direction_s = 0.05;  // only the mass is looked at
  EXPECT_DOUBLE_EQ(grasp.lift(config).object_mass_kg, 2.0 * own.object_mass_kg());
}

TEST(LiftDrive, TheHandDescriptionSaysWhetherFingersSelfLock) {
  const EnvelopingGrasp grasp;
  EXPECT_TRUE(LiftTest(grasp.rig.hand, grasp.rig.object, LiftTestConfig{}).self_locking());
  const HandModel backdrivable =
      barrett_with_drive(grasp.rig.hand, FingerDrive::Type::backdrivable, 0.5);
  EXPECT_FALSE(LiftTest(backdrivable, grasp.rig.object, LiftTestConfig{}).self_locking());
}

// The same weak closing torque (a tenth of the Barrett's) both ways: the
// worm drive holds what the backdrivable drive lets go.
constexpr double kWeakTorque_nm = 0.05;

TEST(LiftDrive, SelfLockingFingersHoldAHeavyObjectEvenWithAWeakTorque) {
  const EnvelopingGrasp grasp;
  const HandModel weak =
      barrett_with_drive(grasp.rig.hand, FingerDrive::Type::self_locking, kWeakTorque_nm);
  const LiftTestResult result = grasp.lift_with(weak, heavy(grasp));
  EXPECT_NEAR(result.object_mass_kg, kHeavy_kg, 1e-9);
  EXPECT_TRUE(result.self_locking);
  EXPECT_TRUE(result.held) << result.max_displacement_m;
  EXPECT_LT(result.max_displacement_m, 0.5 * LiftTestConfig{}.max_displacement_m);
}

TEST(LiftDrive, WeakBackdrivableFingersDropTheSameHeavyObject) {
  const EnvelopingGrasp grasp;
  const HandModel weak =
      barrett_with_drive(grasp.rig.hand, FingerDrive::Type::backdrivable, kWeakTorque_nm);
  const LiftTestResult result = grasp.lift_with(weak, heavy(grasp));
  EXPECT_FALSE(result.self_locking);
  EXPECT_FALSE(result.held);
  EXPECT_GE(result.max_displacement_m, LiftTestConfig{}.max_displacement_m);
}

TEST(LiftDrive, StrongBackdrivableFingersHoldTheDefaultObject) {
  const EnvelopingGrasp grasp;
  const HandModel strong = barrett_with_drive(grasp.rig.hand, FingerDrive::Type::backdrivable, 2.0);
  EXPECT_TRUE(grasp.lift_with(strong, LiftTestConfig{}).held);
}

TEST(LiftDrive, DisplacementLimitIsTheOneApplied) {
  const EnvelopingGrasp grasp;
  LiftTestConfig config;
  config.stop_when_decided = false;  // the whole run's worst motion
  config.duration_per_direction_s = 0.3;
  const LiftTestResult measured = grasp.lift(config);
  ASSERT_TRUE(measured.held);
  ASSERT_GT(measured.max_displacement_m, 0.0);
  config.max_displacement_m = 1.05 * measured.max_displacement_m;
  EXPECT_TRUE(grasp.lift(config).held);
  config.max_displacement_m = 0.95 * measured.max_displacement_m;
  EXPECT_FALSE(grasp.lift(config).held);
}

// The squeeze is simulated once and every direction starts from its end.
TEST(LiftDrive, GravityStartsAfterASqueezeWithoutGravity) {
  const EnvelopingGrasp grasp;
  LiftTestConfig config;
  config.stop_when_decided = false;
  config.duration_per_direction_s = 0.2;
  config.settle_s = 0.1;
  const LiftTestResult squeezed = grasp.lift(config);
  EXPECT_NEAR(squeezed.simulated_s, 0.1 + 6.0 * 0.2, 1e-9);
  // The fingers already touch: the squeeze moves the object a little only.
  EXPECT_LT(squeezed.settle_displacement_m, 0.002);
  config.settle_s = 0.0;
  const LiftTestResult unsqueezed = grasp.lift(config);
  EXPECT_NEAR(unsqueezed.simulated_s, 6.0 * 0.2, 1e-9);
  EXPECT_EQ(unsqueezed.settle_displacement_m, 0.0);
}

}  // namespace
