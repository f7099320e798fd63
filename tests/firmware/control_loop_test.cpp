// The RT loop's cycle against the port doubles: data flow, no allocation
// after arming, watchdogs and faults (checking the commands sent afterwards),
// command-to-motion latency.
#include "firmware/control_loop.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "loop_rig.hpp"
#include "test_support/allocation_counter.hpp"

namespace {

using firmware::InteractionState;
using firmware::LifecycleState;
using firmware_test::ActuatorCall;
using firmware_test::LoopRig;
using firmware_test::solution_at;

TEST(ControlLoop, SendsNothingBeforeTheFirstMotorFeedback) {
  auto rig = std::make_unique<LoopRig>();
  rig->actuator.answering = false;
  for (int cycle = 0; cycle < 10; ++cycle) {
    rig->cycle_with_sample(0, 0, -0.3);
  }
  EXPECT_EQ(rig->actuator.total_calls(), 0U);
  rig->actuator.answering = true;
  rig->cycle_with_sample(0, 0, -0.3);  // feedback arrives at the end of this cycle
  rig->cycle_with_sample(0, 0, -0.3);
  EXPECT_EQ(rig->actuator.count(ActuatorCall::position), 1U);
}

TEST(ControlLoop, PublishesTheHandPoseInTheObjectFrame) {
  firmware::ControllerConfig config = firmware_test::barrett_test_config();
  config.mounting.X_WorldObject.translation() = planner::Vector3(0.5, 0, 0);
  config.mounting.X_WorldTracker.rotate(Eigen::AngleAxisd(M_PI / 2, planner::Vector3::UnitZ()));
  config.mounting.X_SensorWrist.translation() = planner::Vector3(0, 0, 0.1);
  config.mounting.X_WristHand.translation() = planner::Vector3(0, 0.03, 0);
  auto rig = std::make_unique<LoopRig>(config);
  rig->cycle_with_sample(0.2, 0.0, 0.0);

  const planner::online::HandPoseInput* hand = rig->hand_box.read();
  ASSERT_NE(hand, nullptr);
  hal::WristSample sample;
  sample.position_m = {0.2, 0.0, 0.0};
  const planner::Pose expected = config.mounting.X_WorldObject.inverse() *
                                 config.mounting.X_WorldTracker *
                                 firmware::tracker_sensor_pose(sample) *
                                 config.mounting.X_SensorWrist * config.mounting.X_WristHand;
  const planner::Pose published = planner::from_row_major(hand->X_ObjectHand);
  EXPECT_TRUE(published.isApprox(expected, 1e-12));
  // Tracker x maps to world y: the wrist is at (-0.5, 0.2, 0.1) in the
  // object frame, the hand 30 mm from it along the sensor's y (world -x).
  EXPECT_NEAR(published.translation().x(), -0.53, 1e-12);
  EXPECT_NEAR(published.translation().y(), 0.2, 1e-12);
  EXPECT_NEAR(published.translation().z(), 0.1, 1e-12);
}

TEST(ControlLoop, PreShapesTowardTheNearestSolutionWithinTheEnvelope) {
  auto rig = std::make_unique<LoopRig>();
  rig->publish_snapshot({solution_at(9, 0, 0, 0, 0.3, {0.0, 1.2, 1.0, 0.8})}, rig->now_ns);
  for (int cycle = 0; cycle < 2000; ++cycle) {
    rig->publish_snapshot({solution_at(9, 0, 0, 0, 0.3, {0.0, 1.2, 1.0, 0.8})}, rig->now_ns);
    rig->cycle_with_sample(0, 0, -0.02);  // 20 mm away: opened by 1/10
  }
  EXPECT_EQ(rig->loop.interaction_state(), InteractionState::preshape);
  // (To 1e-4 rad: the wrist filter's micrometre of uncertainty on a still,
  // clean stream counts as nearer, interaction.cpp.)
  EXPECT_NEAR(rig->actuator.last_targets[1], 0.9 * 1.2, 1e-4);
  EXPECT_NEAR(rig->actuator.last_targets[3], 0.9 * 0.8, 1e-4);
  const firmware::ControlTelemetry& telemetry = rig->telemetry();
  EXPECT_TRUE(telemetry.has_selection);
  EXPECT_EQ(telemetry.selected_solution_id, 9U);
  EXPECT_NEAR(telemetry.selected_translation_m, 0.02, 1e-12);
}

// What the session report samples (handctl run --html): the hand pose the
// loop sent the planner, the motors' feedback, the setpoints sent this cycle
// (none while the hand closes on its own), and a copy of each new snapshot
// the loop read, for the one observer.
TEST(ControlLoop, ReportsThePoseFeedbackSetpointsAndSnapshotsItUsed) {
  auto rig = std::make_unique<LoopRig>();
  rig->cycle();
  EXPECT_FALSE(rig->telemetry().has_hand_pose);
  EXPECT_EQ(rig->observed_box.read(), nullptr);
  for (int cycle = 0; cycle < 200; ++cycle) {
    rig->publish_snapshot({solution_at(9, 0, 0, 0, 0.3, {0.0, 1.2, 1.0, 0.8}),
                           solution_at(4, 0.01, 0, 0, 0.2, {0.3, 1.0, 1.0, 1.0})},
                          rig->now_ns);
    rig->cycle_with_sample(0, 0, -0.02);
  }
  const firmware::ControlTelemetry preshaping = rig->telemetry();
  ASSERT_TRUE(preshaping.has_hand_pose);
  const planner::online::HandPoseInput* sent = rig->hand_box.read();
  ASSERT_NE(sent, nullptr);
  EXPECT_EQ(preshaping.X_ObjectHand, sent->X_ObjectHand);
  ASSERT_EQ(preshaping.dof_count, 4U);
  for (std::size_t dof = 0; dof < 4; ++dof) {
    EXPECT_DOUBLE_EQ(preshaping.setpoint_rad[dof], rig->actuator.last_targets[dof]) << dof;
    // The fake's feedback is where it was last sent.
    EXPECT_DOUBLE_EQ(preshaping.measured_rad[dof], rig->actuator.last_targets[dof]) << dof;
  }
  EXPECT_GT(preshaping.setpoint_rad[1], 0.1);  // slew-limited, under way to 0.9 x 1.2
  const planner::online::SolutionSnapshot* observed = rig->observed_box.read();
  ASSERT_NE(observed, nullptr);
  EXPECT_EQ(observed->sequence, rig->sequence);
  ASSERT_EQ(observed->solution_count, 2U);
  EXPECT_EQ(observed->solutions[1].solution_id, 4U);

  rig->commands.press(hal::UserCommand::close, rig->now_ns);
  rig->cycle_with_sample(0, 0, -0.02);
  rig->cycle_with_sample(0, 0, -0.02);
  ASSERT_EQ(rig->actuator.count(ActuatorCall::close), 1U);
  const firmware::ControlTelemetry& closing = rig->telemetry();
  for (std::size_t dof = 0; dof < 4; ++dof) {
    EXPECT_TRUE(std::isnan(closing.setpoint_rad[dof])) << dof;
    EXPECT_DOUBLE_EQ(closing.measured_rad[dof], preshaping.measured_rad[dof]) << dof;
  }
}

TEST(ControlLoop, NoAllocationAfterArming) {
  auto rig = std::make_unique<LoopRig>();
  for (int cycle = 0; cycle < 10; ++cycle) {
    rig->cycle_with_sample(0, 0, -0.2);
  }
  test_support::AllocationScope scope;
  for (int cycle = 0; cycle < 20'000; ++cycle) {
    const double z_m = -0.2 + 0.19 * std::sin(cycle * 1e-3);
    if (cycle % 50 == 0) {
      rig->publish_snapshot({solution_at(1, 0, 0, 0, 0.3, {0.2, 1.2, 1.0, 0.8}),
                             solution_at(2, 0.01, 0, 0, 0.2, {0.4, 1.0, 1.0, 1.0})},
                            rig->now_ns);
    }
    if (cycle % 3000 == 1000) {
      rig->commands.press(hal::UserCommand::close, rig->now_ns);
    }
    if (cycle % 3000 == 2000) {
      rig->commands.press(hal::UserCommand::open, rig->now_ns);
    }
    if (cycle % 7 != 0) {  // and some cycles without a sample
      rig->cycle_with_sample(0.001 * std::cos(cycle * 1e-3), 0, z_m);
    } else {
      rig->cycle();
    }
  }
  EXPECT_EQ(scope.allocations(), 0U);
  EXPECT_GT(rig->actuator.count(ActuatorCall::close), 0U);  // the run did exercise closing
  EXPECT_GT(rig->actuator.count(ActuatorCall::position), 10'000U);
}

// The posture channel on (issue 16 §1): the loop polls it every cycle, the
// wish rides to the planner with the hand pose and into the telemetry, a
// dead channel ends the wish, and none of it allocates.
TEST(ControlLoop, ThePostureWishGoesToThePlannerWithTheHandPose) {
  firmware::ControllerConfig config = firmware_test::barrett_test_config();
  config.posture_channel.enabled = true;
  config.posture_channel.channel_count = 1;
  config.posture_channel.channels[0].eigengrasp = 0;
  config.posture_channel.channels[0].amplitude_at_0 = -1.0;
  config.posture_channel.channels[0].amplitude_at_1 = 1.0;
  auto rig = std::make_unique<LoopRig>(config);
  rig->posture.set(0.75, rig->now_ns);
  for (int cycle = 0; cycle < 10; ++cycle) {
    rig->cycle_with_sample(0, 0, -0.2);
  }
  const planner::online::HandPoseInput* sent = rig->hand_box.read();
  ASSERT_NE(sent, nullptr);
  ASSERT_TRUE(sent->posture_wish.wishes(0));
  EXPECT_NEAR(sent->posture_wish.amplitudes[0], 0.5, 0.05);
  EXPECT_TRUE(rig->telemetry().posture_wish.wishes(0));
  EXPECT_EQ(rig->posture.polls, 10u);
  test_support::AllocationScope scope;
  for (int cycle = 0; cycle < 2000; ++cycle) {
    rig->posture.set(0.5 + 0.4 * std::sin(cycle * 1e-2), rig->now_ns);
    rig->cycle_with_sample(0, 0, -0.2);
  }
  EXPECT_EQ(scope.allocations(), 0U);
  // The device gone: after the stale time (100 ms) no wish.
  rig->posture.status = hal::Status::closed;
  for (int cycle = 0; cycle < 60; ++cycle) {
    rig->cycle_with_sample(0, 0, -0.2);
  }
  const planner::online::HandPoseInput* after = rig->hand_box.read();
  ASSERT_NE(after, nullptr);
  EXPECT_FALSE(after->posture_wish.any());
  EXPECT_EQ(rig->telemetry().posture_channel.stale_losses, 1u);
  EXPECT_EQ(rig->telemetry().posture_channel.device_errors, 60u);
}

TEST(ControlLoop, APostureChannelOffInTheConfigurationIsNeverPolled) {
  auto rig = std::make_unique<LoopRig>();
  rig->posture.set(0.75, rig->now_ns);
  rig->cycle_with_sample(0, 0, -0.2);
  EXPECT_EQ(rig->posture.polls, 0u);
  const planner::online::HandPoseInput* sent = rig->hand_box.read();
  ASSERT_NE(sent, nullptr);
  EXPECT_FALSE(sent->posture_wish.any());
}

TEST(ControlLoop, CloseReachesTheActuatorWithinTwoCycles) {
  auto rig = std::make_unique<LoopRig>();
  rig->cycle_with_sample(0, 0, -0.1);
  hal::TimeNs worst_latency_ns = 0;
  for (int trial = 0; trial < 50; ++trial) {
    rig->cycle_with_sample(0, 0, -0.1);
    // Press at a varying phase between two cycles.
    const hal::TimeNs pressed_ns = rig->now_ns + (rig->period_ns * trial) / 50;
    rig->commands.press(hal::UserCommand::close, pressed_ns);
    const std::uint64_t closes_before = rig->actuator.count(ActuatorCall::close);
    int cycles = 0;
    while (rig->actuator.count(ActuatorCall::close) == closes_before && cycles < 10) {
      rig->cycle_with_sample(0, 0, -0.1);
      ++cycles;
    }
    ASSERT_EQ(rig->actuator.count(ActuatorCall::close), closes_before + 1);
    const hal::TimeNs latency_ns = rig->now_ns - pressed_ns;
    worst_latency_ns = std::max(worst_latency_ns, latency_ns);
    EXPECT_LE(cycles, 2);
    EXPECT_EQ(rig->telemetry().last_close_latency_ns, latency_ns);
    rig->commands.press(hal::UserCommand::open, rig->now_ns);
    rig->cycle_with_sample(0, 0, -0.1);
  }
  EXPECT_LE(worst_latency_ns, 2 * rig->period_ns);
  RecordProperty("worst_close_latency_us", static_cast<int>(worst_latency_ns / 1000));
}

TEST(ControlLoop, SilentTrackerHoldsThePostureAndRefusesToClose) {
  auto rig = std::make_unique<LoopRig>();
  rig->publish_snapshot({solution_at(1, 0, 0, 0, 0.3, {0.0, 1.2, 1.0, 0.8})}, rig->now_ns);
  for (int cycle = 0; cycle < 200; ++cycle) {
    rig->cycle_with_sample(0, 0, -0.05);
  }
  // Mid-motion toward a nearer pre-shape, the tracker goes silent.
  rig->cycle_with_sample(0, 0, -0.0);
  for (int cycle = 0; cycle < 50; ++cycle) {  // 100 ms: still within the watchdog time
    rig->cycle();
  }
  rig->cycle();
  const firmware::ControlTelemetry& telemetry = rig->telemetry();
  EXPECT_FALSE(telemetry.tracker_ok);
  const auto held = rig->actuator.last_targets;
  for (int cycle = 0; cycle < 200; ++cycle) {  // the envelope brakes, then nothing moves
    rig->cycle();
  }
  const auto after_braking = rig->actuator.last_targets;
  for (std::size_t dof = 1; dof < 4; ++dof) {
    EXPECT_LT(std::abs(after_braking[dof] - held[dof]), 0.06);  // braking: v^2 / 2a = 0.05
  }
  rig->commands.press(hal::UserCommand::close, rig->now_ns);
  for (int cycle = 0; cycle < 20; ++cycle) {
    rig->cycle();
    for (std::size_t dof = 0; dof < 4; ++dof) {
      EXPECT_DOUBLE_EQ(rig->actuator.last_targets[dof], after_braking[dof]);
    }
  }
  EXPECT_EQ(rig->actuator.count(ActuatorCall::close), 0U);
  EXPECT_EQ(rig->telemetry().close_refused, 1U);

  rig->cycle_with_sample(0, 0, -0.0);  // back: closing is possible again
  rig->commands.press(hal::UserCommand::close, rig->now_ns);
  rig->cycle_with_sample(0, 0, -0.0);
  EXPECT_EQ(rig->actuator.count(ActuatorCall::close), 1U);
}

void expect_latched_stop_after(firmware::ActuatorHealth health, firmware::TransitionReason reason) {
  auto rig = std::make_unique<LoopRig>();
  for (int cycle = 0; cycle < 20; ++cycle) {
    rig->cycle_with_sample(0, 0, -0.1);
  }
  rig->actuator.clear_counts();
  rig->actuator.health_value = health;
  rig->cycle_with_sample(0, 0, -0.1);
  EXPECT_EQ(rig->lifecycle.state(), LifecycleState::fault);
  EXPECT_EQ(rig->lifecycle.fault_reason(), reason);
  EXPECT_EQ(rig->actuator.last_call(), ActuatorCall::stop);  // stopped in the cycle it was seen

  // Even once the bus recovers, nothing moves until the fault is cleared and
  // the controller is re-armed; commands are not acted upon.
  rig->actuator.health_value = firmware::ActuatorHealth::ok;
  rig->commands.press(hal::UserCommand::close, rig->now_ns);
  for (int cycle = 0; cycle < 100; ++cycle) {
    rig->cycle_with_sample(0, 0, -0.1);
  }
  EXPECT_EQ(rig->actuator.count(ActuatorCall::stop), 1U);
  EXPECT_EQ(rig->actuator.total_calls(), 1U);
  EXPECT_EQ(rig->lifecycle.state(), LifecycleState::fault);

  rig->commands.press(hal::UserCommand::clear_fault, rig->now_ns);
  rig->cycle_with_sample(0, 0, -0.1);
  EXPECT_EQ(rig->lifecycle.state(), LifecycleState::configured);
  EXPECT_EQ(rig->actuator.total_calls(), 1U);
  rig->lifecycle.arm(rig->now_ns);
  rig->cycle_with_sample(0, 0, -0.1);
  EXPECT_EQ(rig->actuator.count(ActuatorCall::position), 1U);
}

TEST(ControlLoop, MotorNotAnsweringStopsTheMotorsAndLatchesAFault) {
  expect_latched_stop_after(firmware::ActuatorHealth::not_answering,
                            firmware::TransitionReason::actuator_not_answering);
}

TEST(ControlLoop, BusFaultStopsTheMotorsAndLatchesAFault) {
  expect_latched_stop_after(firmware::ActuatorHealth::bus_fault,
                            firmware::TransitionReason::actuator_bus_fault);
}

// The recovery gesture (handctl.yaml recovery.*: 3 "open" presses within 2 s).
void press_open_times(LoopRig& rig, int presses, int cycles_between) {
  for (int press = 0; press < presses; ++press) {
    rig.commands.press(hal::UserCommand::open, rig.now_ns);
    for (int cycle = 0; cycle < cycles_between; ++cycle) {
      rig.cycle_with_sample(0, 0, -0.1);
    }
  }
}

std::unique_ptr<LoopRig> rig_with_lost_actuator() {
  auto rig = std::make_unique<LoopRig>();
  for (int cycle = 0; cycle < 20; ++cycle) {
    rig->cycle_with_sample(0, 0, -0.1);
  }
  rig->actuator.health_value = firmware::ActuatorHealth::not_answering;
  rig->cycle_with_sample(0, 0, -0.1);
  EXPECT_EQ(rig->lifecycle.state(), LifecycleState::fault);
  return rig;
}

TEST(ControlLoop, RecoveryGestureIsRefusedWhileTheActuatorIsLostThenReArms) {
  auto rig = rig_with_lost_actuator();
  press_open_times(*rig, 3, 50);  // 3 presses 0.1 s apart, the hand still lost
  EXPECT_EQ(rig->lifecycle.state(), LifecycleState::fault);
  EXPECT_EQ(rig->telemetry().recoveries_refused, 1U);
  EXPECT_EQ(rig->telemetry().recoveries, 0U);

  rig->actuator.health_value = firmware::ActuatorHealth::ok;  // answers again
  rig->actuator.clear_counts();
  press_open_times(*rig, 3, 50);
  EXPECT_EQ(rig->lifecycle.state(), LifecycleState::armed);
  EXPECT_EQ(rig->telemetry().recoveries, 1U);
  EXPECT_GT(rig->actuator.count(ActuatorCall::position), 0U) << "commanded again";
}

TEST(ControlLoop, RecoveryNeedsEveryPressWithinTheWindow) {
  auto rig = rig_with_lost_actuator();
  rig->actuator.health_value = firmware::ActuatorHealth::ok;
  press_open_times(*rig, 2, 1100);  // two presses, then 2.2 s of nothing: no gesture
  EXPECT_EQ(rig->lifecycle.state(), LifecycleState::fault);
  press_open_times(*rig, 3, 600);  // 1.2 s apart: any three span 2.4 s
  EXPECT_EQ(rig->lifecycle.state(), LifecycleState::fault);
  EXPECT_EQ(rig->telemetry().recoveries + rig->telemetry().recoveries_refused, 0U);
}

TEST(ControlLoop, RecoveryIsRefusedWhileTheTrackerIsSilent) {
  auto rig = rig_with_lost_actuator();
  rig->actuator.health_value = firmware::ActuatorHealth::ok;
  for (int cycle = 0; cycle < 100; ++cycle) {  // 0.2 s without samples: silent
    rig->cycle();
  }
  for (int press = 0; press < 3; ++press) {
    rig->commands.press(hal::UserCommand::open, rig->now_ns);
    rig->cycle();
  }
  EXPECT_EQ(rig->lifecycle.state(), LifecycleState::fault);
  EXPECT_EQ(rig->telemetry().recoveries_refused, 1U);
}

TEST(ControlLoop, UserStopStopsTheMotorsAndLatchesAFault) {
  auto rig = std::make_unique<LoopRig>();
  for (int cycle = 0; cycle < 5; ++cycle) {
    rig->cycle_with_sample(0, 0, -0.1);
  }
  rig->commands.press(hal::UserCommand::stop, rig->now_ns);
  rig->cycle_with_sample(0, 0, -0.1);
  EXPECT_EQ(rig->lifecycle.state(), LifecycleState::fault);
  EXPECT_EQ(rig->lifecycle.fault_reason(), firmware::TransitionReason::user_stop);
  EXPECT_EQ(rig->actuator.last_call(), ActuatorCall::stop);
}

TEST(ControlLoop, StalledPlannerKeepsTheLastSolutionAndIsReported) {
  auto rig = std::make_unique<LoopRig>();
  rig->publish_snapshot({solution_at(4, 0, 0, 0, 0.3, {0.0, 1.2, 1.0, 0.8})}, rig->now_ns);
  for (int cycle = 0; cycle < 400; ++cycle) {  // 0.8 s: not stalled yet
    rig->cycle_with_sample(0, 0, -0.05);
  }
  EXPECT_FALSE(rig->telemetry().planner_stalled);
  for (int cycle = 0; cycle < 200; ++cycle) {  // 1.2 s without a heartbeat
    rig->cycle_with_sample(0, 0, -0.05);
  }
  const firmware::ControlTelemetry& telemetry = rig->telemetry();
  EXPECT_TRUE(telemetry.planner_stalled);
  EXPECT_EQ(rig->loop.interaction_state(), InteractionState::preshape);
  EXPECT_EQ(telemetry.selected_solution_id, 4U);
  EXPECT_EQ(rig->lifecycle.state(), LifecycleState::armed);  // not a fault
}

TEST(ControlLoop, ShutdownCommandIsReportedToTheControlThread) {
  auto rig = std::make_unique<LoopRig>();
  EXPECT_FALSE(rig->loop.shutdown_requested());
  rig->commands.press(hal::UserCommand::shutdown, rig->now_ns);
  rig->cycle();
  EXPECT_TRUE(rig->loop.shutdown_requested());
}

}  // namespace
