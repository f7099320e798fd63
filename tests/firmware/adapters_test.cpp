// The adapters over the real drivers, against the simulated devices in
// lockstep: BarrettHandActuator (HandLink on the virtual CAN bus, puck
// emulator on the other end) under the full ControlLoop, and
// FlockWristTracker (FlockTracker on a serial pipe).
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "doubles.hpp"
#include "drivers/flock/flock_tracker.hpp"
#include "firmware/flock_wrist_tracker.hpp"
#include "hand_loop_rig.hpp"
#include "sim/flock_record_encoder.hpp"
#include "sim/serial_pipe.hpp"
#include "test_support/allocation_counter.hpp"

namespace {

namespace barrett = drivers::barrett;
using firmware::InteractionState;
using firmware::LifecycleState;
using firmware_test::HandLoopRig;
using firmware_test::kPeriodNs;
using firmware_test::solution_at;

TEST(BarrettHandActuator, LoopPreShapesTheEmulatedHandThenClosesAndHolds) {
  auto rig = std::make_unique<HandLoopRig>();
  ASSERT_TRUE(rig->brought_up);
  const auto solution = solution_at(3, 0, 0, 0, 0.3, {0.4, 1.0, 0.9, 0.8});
  for (int cycle = 0; cycle < 1500; ++cycle) {  // 3 s at 20 mm: opened by 1/10
    rig->publish(solution);
    rig->cycle(-0.02);
  }
  ASSERT_EQ(rig->loop->interaction_state(), InteractionState::preshape);
  const std::uint8_t tstop_id = *rig->table.id(barrett::Property::tstop);
  EXPECT_EQ(rig->emulator.property(0, tstop_id), 0);  // streaming needs TSTOP 0
  EXPECT_NEAR(rig->emulator.spread_angle_rad(), 0.4, 2e-3);
  EXPECT_NEAR(rig->emulator.finger_angles(0).inner_rad, 0.9 * 1.0, 2e-3);
  EXPECT_NEAR(rig->emulator.finger_angles(2).inner_rad, 0.9 * 0.8, 2e-3);

  rig->commands.press(hal::UserCommand::close, rig->clock.now_ns());
  rig->cycle(-0.02);
  EXPECT_EQ(rig->loop->interaction_state(), InteractionState::closing);
  const std::int32_t expected_mt = barrett::puck_torque_from_joint_nm(
      rig->config.close_torque_nm, barrett::JointConversion{}.finger_inner_ratio,
      barrett::JointConversion{});
  rig->cycle(-0.02);
  EXPECT_EQ(rig->emulator.property(0, *rig->table.id(barrett::Property::mt)), expected_mt);
  EXPECT_EQ(rig->emulator.property(1, tstop_id), 250);  // the close stops on a stall
  for (int cycle = 0; cycle < 3000 && rig->loop->interaction_state() == InteractionState::closing;
       ++cycle) {
    rig->cycle(-0.02);
  }
  EXPECT_EQ(rig->loop->interaction_state(), InteractionState::holding);
  // Free space: the fingers closed well past the pre-shape.
  EXPECT_GT(rig->emulator.finger_angles(0).inner_rad, 1.5);
  EXPECT_NEAR(rig->emulator.spread_angle_rad(), 0.4, 2e-3);  // the spread did not close
  EXPECT_EQ(rig->lifecycle.state(), LifecycleState::armed);
}

TEST(BarrettHandActuator, CyclesOverTheRealDriverDoNotAllocate) {
  auto rig = std::make_unique<HandLoopRig>();
  ASSERT_TRUE(rig->brought_up);
  const auto solution = solution_at(3, 0, 0, 0, 0.3, {0.4, 1.0, 0.9, 0.8});
  for (int cycle = 0; cycle < 10; ++cycle) {
    rig->cycle(-0.05);
  }
  test_support::AllocationScope scope;
  for (int cycle = 0; cycle < 2000; ++cycle) {
    rig->publish(solution);
    rig->cycle(-0.05 + 0.00002 * cycle);
  }
  EXPECT_EQ(scope.allocations(), 0U);  // loop, adapter, driver and emulator together
}

TEST(BarrettHandActuator, SilentPuckLatchesAFaultAndIdlesTheOthers) {
  auto rig = std::make_unique<HandLoopRig>();
  ASSERT_TRUE(rig->brought_up);
  for (int cycle = 0; cycle < 100; ++cycle) {
    rig->cycle(-0.3);
  }
  ASSERT_EQ(rig->lifecycle.state(), LifecycleState::armed);
  EXPECT_EQ(rig->puck_mode(0), static_cast<std::int32_t>(barrett::Mode::pid));
  rig->emulator.set_puck_silent(1, true);
  for (int cycle = 0; cycle < 20 && rig->lifecycle.state() == LifecycleState::armed; ++cycle) {
    rig->cycle(-0.3);
  }
  EXPECT_EQ(rig->lifecycle.state(), LifecycleState::fault);
  EXPECT_EQ(rig->lifecycle.fault_reason(), firmware::TransitionReason::actuator_not_answering);
  rig->cycle(-0.3);
  for (const std::size_t puck : {0U, 2U, 3U}) {
    EXPECT_EQ(rig->puck_mode(puck), static_cast<std::int32_t>(barrett::Mode::idle)) << puck;
  }
}

TEST(BarrettHandActuator, HostBusOffLatchesABusFault) {
  auto rig = std::make_unique<HandLoopRig>();
  ASSERT_TRUE(rig->brought_up);
  for (int cycle = 0; cycle < 20; ++cycle) {
    rig->cycle(-0.3);
  }
  rig->bus.endpoint(0).inject_state(hal::CanBusState::bus_off);
  rig->cycle(-0.3);
  EXPECT_EQ(rig->lifecycle.state(), LifecycleState::fault);
  EXPECT_EQ(rig->lifecycle.fault_reason(), firmware::TransitionReason::actuator_bus_fault);
}

TEST(BarrettHandActuator, FailedSendsOfTheCloseAndOfTheStreamStartAreCountedByTheLink) {
  auto rig = std::make_unique<HandLoopRig>();
  ASSERT_TRUE(rig->brought_up);
  rig->bus.endpoint(0).inject_state(hal::CanBusState::bus_off);
  const std::uint64_t before = rig->link->counters().send_failures;
  EXPECT_EQ(rig->actuator->close_with_torque_stop(0.3), hal::Status::bus_off);
  // MT, TSTOP and CMD to each of F1..F3: nine frames, none sent.
  EXPECT_EQ(rig->link->counters().send_failures - before, 9U);
  // Streaming starts with TSTOP 0 to the four pucks, then MODE PID to the hand.
  const std::array<double, 4> open{};
  EXPECT_EQ(rig->actuator->set_position_targets(open), hal::Status::bus_off);
  EXPECT_EQ(rig->link->counters().send_failures - before, 9U + 5U);
}

TEST(FlockWristTracker, DeliversDecodedSamplesAndCountsRejectedBytes) {
  sim::SimulatedClock time;
  sim::DeviceSteppingClock clock{time};
  sim::SerialPipe pipe{1024};
  drivers::flock::TrackerConfig config;
  drivers::flock::FlockTracker driver(pipe.host_end(), clock, config);
  ASSERT_EQ(driver.start_listen_only(), hal::Status::ok);
  firmware::FlockWristTracker tracker(driver);

  hal::WristSample sample;
  EXPECT_EQ(tracker.poll(sample), hal::Status::would_block);

  sim::TrackerPose pose;
  pose.position_m = {0.10, -0.05, 0.20};
  std::array<std::uint8_t, sim::kMaxFlockRecordBytes> record{};
  const std::size_t length =
      sim::encode_flock_record(sim::FlockRecordFormat::position_angles, pose, 36.0, record);
  const std::array<std::uint8_t, 3> noise{0x01, 0x02, 0x03};  // no phasing bit: dropped
  std::size_t written = 0;
  ASSERT_EQ(pipe.device_end().write(noise, written), hal::Status::ok);
  ASSERT_EQ(pipe.device_end().write({record.data(), length}, written), hal::Status::ok);

  ASSERT_EQ(tracker.poll(sample), hal::Status::ok);
  EXPECT_NEAR(sample.position_m[0], 0.10, 1e-3);
  EXPECT_NEAR(sample.position_m[1], -0.05, 1e-3);
  EXPECT_NEAR(sample.position_m[2], 0.20, 1e-3);
  EXPECT_EQ(tracker.counters().samples, 1U);
  EXPECT_EQ(tracker.counters().rejected_bytes, 3U);
  EXPECT_EQ(tracker.poll(sample), hal::Status::would_block);
}

}  // namespace
