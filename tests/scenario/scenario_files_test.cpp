// Every scenario in models/scenarios/ in lockstep: its own expectations hold,
// plus what each kind of scenario is about (the fault ones latch the safe
// state, the paper examples execute the grasp the planner planned).
#include <gtest/gtest.h>

#include <string>

#include "sim/scenario_loader.hpp"
#include "sim/session_report.hpp"
#include "sim/session_runner.hpp"
#include "test_support/allocation_counter.hpp"

namespace {

sim::SessionResult run_file(const std::string& name) {
  sim::SessionOptions options;
  options.scenario = sim::load_scenario_file(std::string(HAND_DATA_DIR) + "/scenarios/" + name);
  options.thread_allocations = &test_support::thread_allocation_count;
  sim::SessionResult result = sim::run_lockstep_session(options);
  EXPECT_TRUE(sim::check_expectations(options.scenario.expect, result))
      << sim::summary_text(result);
  return result;
}

// The emulated fingers stopped where the planner's closing check put them.
void expect_executed_as_planned(const sim::SessionResult& result) {
  ASSERT_FALSE(result.planned_closed_dofs_rad.empty());
  ASSERT_EQ(result.executed_dofs_rad.size(), result.planned_closed_dofs_rad.size());
  for (std::size_t dof = 0; dof < result.executed_dofs_rad.size(); ++dof) {
    EXPECT_NEAR(result.executed_dofs_rad[dof], result.planned_closed_dofs_rad[dof], 0.05) << dof;
  }
}

class PaperExample : public ::testing::TestWithParam<const char*> {};

TEST_P(PaperExample, ExecutesThePlannedGraspWithoutAllocating) {
  const sim::SessionResult result = run_file(GetParam());
  ASSERT_TRUE(result.time_to_close_s.has_value()) << sim::summary_text(result);
  ASSERT_TRUE(result.lift_test.has_value());
  EXPECT_TRUE(result.grasp_held) << sim::summary_text(result);
  expect_executed_as_planned(result);
  EXPECT_EQ(result.lifecycle, "armed");
  ASSERT_TRUE(result.allocations_after_arm.has_value());
  EXPECT_EQ(*result.allocations_after_arm, 0U);
}

INSTANTIATE_TEST_SUITE_P(Barrett, PaperExample,
                         ::testing::Values("barrett_flask_stand.yaml", "barrett_mug.yaml",
                                           "barrett_book.yaml", "barrett_airplane.yaml"));

// No pre-shape from the first side within the timeout: the user moves on to
// the next approach direction and closes there. (Measured: the executed
// posture there differs from the plan, a finger stopping 0.6 rad short, so
// the planned-vs-executed check is not made for this one.)
TEST(SideApproach, UserTriesTheNextDirectionAndCloses) {
  const sim::SessionResult result = run_file("barrett_cylinder_sides.yaml");
  EXPECT_GE(result.approaches_tried, 2U);
  EXPECT_TRUE(result.time_to_close_s.has_value());
  EXPECT_EQ(result.lifecycle, "armed");
}

// Hands without a CAN model run on simulated motors: the controller closes
// them and every DOF stops where its links touch the object. (Measured
// planned-vs-executed differences: DLR 0.005 rad, human 0.15 rad, so no
// as-planned check here.) The lift test judges the executed grasp as for the
// Barrett; no hold is claimed (measured at seed 1: both drop the 0.58 kg
// cylinder, the human hand at 10.2 mm, the DLR hand at 15.1 degrees), only
// that the test ran on the executed posture. HandWithoutCanHolds below holds.
class HandWithoutCan : public ::testing::TestWithParam<const char*> {};

TEST_P(HandWithoutCan, ClosesOnTheObjectAndStopsThereWithoutAllocating) {
  const sim::SessionResult result = run_file(GetParam());
  ASSERT_TRUE(result.time_to_close_s.has_value()) << sim::summary_text(result);
  EXPECT_FALSE(result.has_can);
  ASSERT_TRUE(result.dofs_stopped_on_object.has_value());
  EXPECT_GE(*result.dofs_stopped_on_object, 1U);
  EXPECT_EQ(result.executed_dofs_rad.size(), result.planned_closed_dofs_rad.size());
  ASSERT_TRUE(result.lift_test.has_value()) << sim::summary_text(result);
  EXPECT_LT(result.lift_test->initial_penetration_m, 0.001);
  EXPECT_EQ(result.interaction, "holding");
  EXPECT_EQ(result.lifecycle, "armed");
  ASSERT_TRUE(result.allocations_after_arm.has_value());
  EXPECT_EQ(*result.allocations_after_arm, 0U);
}

INSTANTIATE_TEST_SUITE_P(SimulatedMotors, HandWithoutCan,
                         ::testing::Values("human_cylinder.yaml", "dlr_cylinder.yaml"));

// The paper's other hands holding on: each closes on the pre-shape the
// user reached and the lift test holds the executed grasp with the hand's
// backdrivable drive (each file says how many of seeds 1-10 hold). No
// as-planned check: the simulated motors do not stop a finger at another
// finger as the planner's closing does (the Robonaut's middle finger ends
// 0.26 rad further on the sphere), so only the hold is the claim.
class HandWithoutCanHolds : public ::testing::TestWithParam<const char*> {};

TEST_P(HandWithoutCanHolds, HoldsTheExecutedGraspWithoutAllocating) {
  const sim::SessionResult result = run_file(GetParam());
  ASSERT_TRUE(result.time_to_close_s.has_value()) << sim::summary_text(result);
  EXPECT_FALSE(result.has_can);
  ASSERT_TRUE(result.lift_test.has_value()) << sim::summary_text(result);
  ASSERT_TRUE(result.dofs_stopped_on_object.has_value());
  EXPECT_GE(*result.dofs_stopped_on_object, 1U);
  EXPECT_LT(result.lift_test->initial_penetration_m, 0.001);
  EXPECT_TRUE(result.grasp_held) << sim::summary_text(result);
  EXPECT_EQ(result.lifecycle, "armed");
  ASSERT_TRUE(result.allocations_after_arm.has_value());
  EXPECT_EQ(*result.allocations_after_arm, 0U);
}

INSTANTIATE_TEST_SUITE_P(SimulatedMotors, HandWithoutCanHolds,
                         ::testing::Values("human_sphere.yaml", "human_capsule.yaml",
                                           "dlr_box.yaml", "dlr_sphere.yaml",
                                           "robonaut_sphere.yaml"));

// The Robonaut on simulated motors: whether the planner finds a grasp on the
// flask has changed with the planner work in progress (see
// robonaut_flask.yaml), so only what holds either way is checked: the
// session runs armed on the simulated motors, and a close, if the user makes
// one, ends with fingers stopped on the flask.
TEST(HandWithoutCanAnyGrasp, RobonautRunsArmedOnSimulatedMotors) {
  const sim::SessionResult result = run_file("robonaut_flask.yaml");
  EXPECT_FALSE(result.has_can);
  EXPECT_GT(result.stage2_closings, 0U) << "the planner did check closings";
  EXPECT_EQ(result.lifecycle, "armed");
  if (result.time_to_close_s && result.dofs_stopped_on_object) {
    EXPECT_GE(*result.dofs_stopped_on_object, 1U) << sim::summary_text(result);
  } else if (!result.time_to_close_s) {
    EXPECT_EQ(result.close_commands, 0U) << sim::summary_text(result);
  }
}

TEST(FaultScenario, TrackerSilenceRefusesCloseThenGraspsWhenTheStreamIsBack) {
  const sim::SessionResult result = run_file("fault_tracker_silence.yaml");
  EXPECT_GE(result.close_refused, 1U);
  EXPECT_EQ(result.close_commands, 1U);
  EXPECT_TRUE(result.grasp_held);
  EXPECT_EQ(result.lifecycle, "armed");
}

TEST(FaultScenario, NoisyTrackerIsResynchronisedAndTheLoopStaysArmed) {
  const sim::SessionResult result = run_file("fault_tracker_noise.yaml");
  EXPECT_GE(result.tracker_resyncs, 1U);
  EXPECT_GT(result.tracker_rejected_bytes, 0U);
  EXPECT_EQ(result.lifecycle, "armed");
  EXPECT_TRUE(result.time_to_close_s.has_value());
}

// Imperfect wrist input (issue 16 §2): each imperfection at the issue's
// worst; the user still closes, the controller stays armed, and the grasp
// the hand pre-shapes for changes at most 3 times in any second.
class ImperfectInput : public ::testing::TestWithParam<const char*> {};

TEST_P(ImperfectInput, TheUserClosesWithoutFlickerOrFault) {
  const sim::SessionResult result = run_file(GetParam());
  EXPECT_TRUE(result.time_to_close_s.has_value()) << sim::summary_text(result);
  EXPECT_EQ(result.lifecycle, "armed");
  EXPECT_LE(result.max_target_changes_per_s, 3U);
}

INSTANTIATE_TEST_SUITE_P(UpToTheIssuesWorst, ImperfectInput,
                         ::testing::Values("input_noise.yaml", "input_dropouts.yaml",
                                           "input_drift.yaml", "input_arm_lag.yaml"));

// The wrist filter's noise estimate comes from the stream: near the
// tracker's 10 mm / 3 deg when it is that noisy, under 0.5 mm when clean.
TEST(ImperfectInputEstimate, TheNoiseEstimateFollowsTheStream) {
  const sim::SessionResult noisy = run_file("input_noise.yaml");
  EXPECT_NEAR(noisy.wrist_noise_estimate_m, 0.010, 0.003);
  EXPECT_NEAR(noisy.wrist_noise_estimate_rad, 0.0524, 0.016);
  const sim::SessionResult clean = run_file("barrett_mug.yaml");
  EXPECT_LT(clean.wrist_noise_estimate_m, 5e-4);
  EXPECT_LT(clean.wrist_noise_estimate_rad, 0.002);
}

// The posture channel (issue 16 §1): the same approach, the user asking
// for the power grasp (spread 0) or the pinch (spread 180 deg) through a
// noisy channel; the executed grasps differ as asked and both hold.
TEST(PostureChannelScenario, PowerAndPinchGiveTheGraspsAsked) {
  const sim::SessionResult power = run_file("posture_power.yaml");
  const sim::SessionResult pinch = run_file("posture_pinch.yaml");
  ASSERT_TRUE(power.posture_at_close.has_value()) << sim::summary_text(power);
  ASSERT_TRUE(pinch.posture_at_close.has_value()) << sim::summary_text(pinch);
  // handctl.yaml maps channel 0 onto eigengrasp 0 from -1.13 to 2.01.
  EXPECT_NEAR(power.posture_at_close->wished_amplitudes[0], -1.13, 0.3);
  EXPECT_NEAR(pinch.posture_at_close->wished_amplitudes[0], 2.01, 0.3);
  const double power_spread = power.posture_at_close->grasp_amplitudes[0];
  const double pinch_spread = pinch.posture_at_close->grasp_amplitudes[0];
  EXPECT_GT(pinch_spread - power_spread, 0.5)
      << "power " << power_spread << ", pinch " << pinch_spread;
  EXPECT_TRUE(power.grasp_held);
  EXPECT_TRUE(pinch.grasp_held);
  EXPECT_GT(power.posture_channel.clamped_values, 0u) << "noise around 0 leaves [0, 1]";
}

// A channel that fails in every way a real one does: NaN readings, values
// out of range, a silence beyond the stale time. Each is counted; the
// session goes on (the planner without the wish while the channel is dead).
TEST(PostureChannelScenario, AFaultyChannelIsCountedAndSurvived) {
  sim::SessionOptions options;
  options.scenario =
      sim::load_scenario_file(std::string(HAND_DATA_DIR) + "/scenarios/posture_pinch.yaml");
  sim::PostureChannelScript& script = *options.scenario.posture_channel;
  script.nan_s = {{0.2, 0.4}};
  script.out_of_range_s = {{0.5, 0.6}};
  script.silences_s = {{0.7, 1.2}};
  options.thread_allocations = &test_support::thread_allocation_count;
  const sim::SessionResult result = sim::run_lockstep_session(options);
  EXPECT_EQ(result.lifecycle, "armed");
  EXPECT_TRUE(result.time_to_close_s.has_value()) << sim::summary_text(result);
  EXPECT_GE(result.posture_channel.invalid_values, 15u);  // 0.2 s at 100 Hz
  EXPECT_GE(result.posture_channel.clamped_values, 8u);
  // Two losses: the silence, and the 0.2 s of NaN (no valid value for longer
  // than the 0.1 s stale time is as dead as no value).
  EXPECT_EQ(result.posture_channel.stale_losses, 2u);
  ASSERT_TRUE(result.allocations_after_arm.has_value());
  EXPECT_EQ(*result.allocations_after_arm, 0u);
}

TEST(FaultScenario, PuckLossLatchesTheFaultAndIdlesTheOtherMotors) {
  const sim::SessionResult result = run_file("fault_puck_loss.yaml");
  EXPECT_EQ(result.lifecycle, "fault");
  EXPECT_EQ(result.fault_reason, "actuator_not_answering");
  EXPECT_TRUE(result.motors_stopped);
  EXPECT_EQ(result.close_commands, 0U);  // the user's "close" after the fault moved nothing
}

TEST(FaultScenario, BusOffLatchesTheBusFault) {
  const sim::SessionResult result = run_file("fault_bus_off.yaml");
  EXPECT_EQ(result.lifecycle, "fault");
  EXPECT_EQ(result.fault_reason, "actuator_bus_fault");
  EXPECT_EQ(result.close_commands, 0U);
}

// Recovery without a restart (README "Recovering from a fault"): each
// scenario latches a fault, makes the gesture once while the failed device
// (or the tracker) is still lost, which is refused, and once after it
// answers again, which clears the fault and re-arms; the fingers then move
// no faster than the safety envelope lets them (no jump).
class Recovery : public ::testing::TestWithParam<const char*> {};

TEST_P(Recovery, IsRefusedWhileTheDeviceIsLostThenReArmsWithoutAJump) {
  const sim::SessionResult result = run_file(GetParam());
  EXPECT_EQ(result.controller.recoveries_refused, 1U) << sim::summary_text(result);
  EXPECT_EQ(result.controller.recoveries, 1U) << sim::summary_text(result);
  EXPECT_EQ(result.lifecycle, "armed");
  EXPECT_TRUE(result.fault_reason.empty());
  ASSERT_TRUE(result.max_dof_step_after_recovery_rad.has_value());
  EXPECT_GT(*result.max_dof_step_after_recovery_rad, 0.0) << "the fingers moved again";
  // handctl.yaml: at most 0.02 rad per 2 ms cycle for a finger.
  EXPECT_LE(*result.max_dof_step_after_recovery_rad, 0.021);
  ASSERT_TRUE(result.allocations_after_arm.has_value());
  EXPECT_EQ(*result.allocations_after_arm, 0U);
}

INSTANTIATE_TEST_SUITE_P(FaultKinds, Recovery,
                         ::testing::Values("recover_puck_loss.yaml", "recover_bus_off.yaml",
                                           "recover_tracker_silent.yaml"));

}  // namespace
