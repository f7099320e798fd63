// The RT loop driven by PeriodicDriver under a simulated clock for 10^6
// cycles (33 simulated minutes): deterministic timing, no overrun, no fault,
// the setpoint always inside the joint limits.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "firmware/periodic_driver.hpp"
#include "loop_rig.hpp"
#include "test_support/allocation_counter.hpp"

namespace {

using firmware_test::ActuatorCall;
using firmware_test::LoopRig;
using firmware_test::ManualClock;
using firmware_test::solution_at;

// Drives the rig's loop from its own clock instead of rig.now_ns.
struct DrivenRig {
  DrivenRig() : driver(clock, rig->loop, rig->lifecycle, *rig->log, 500.0, 5) {}
  std::unique_ptr<LoopRig> rig = std::make_unique<LoopRig>();
  ManualClock clock;
  firmware::PeriodicDriver driver;
};

TEST(Lockstep, OneMillionCyclesUnderASimulatedClock) {
  constexpr std::uint64_t kCycles = 1'000'000;
  auto driven = std::make_unique<DrivenRig>();
  LoopRig& rig = *driven->rig;
  const firmware::ControllerConfig& config = rig.config;
  driven->driver.start();
  const hal::TimeNs start_ns = driven->clock.now_ns();

  test_support::AllocationScope scope;
  for (std::uint64_t cycle = 0; cycle < kCycles; ++cycle) {
    const hal::TimeNs now_ns = driven->clock.now_ns();
    // The user sweeps toward the object and back every 20 s, closing and
    // opening on the way; the planner publishes at 5 Hz.
    const double phase = static_cast<double>(cycle % 10'000) / 10'000.0;
    const double z_m = -0.25 * std::abs(1.0 - 2.0 * phase);
    rig.tracker.deliver_at(0.002 * std::sin(phase * 6.28), 0, z_m, now_ns);
    if (cycle % 100 == 0) {
      rig.publish_snapshot(
          {solution_at(1 + (cycle / 50'000) % 3, 0, 0, 0, 0.3, {0.3, 1.3, 1.2, 1.1})}, now_ns);
    }
    if (cycle % 10'000 == 5'000) {
      rig.commands.press(hal::UserCommand::close, now_ns);
    }
    if (cycle % 10'000 == 6'000) {
      rig.commands.press(hal::UserCommand::open, now_ns);
    }
    ASSERT_TRUE(driven->driver.step());
    const auto setpoint = rig.loop.setpoint();
    for (std::size_t dof = 0; dof < setpoint.size(); ++dof) {
      ASSERT_GE(setpoint[dof], config.dofs[dof].limits.min_rad);
      ASSERT_LE(setpoint[dof], config.dofs[dof].limits.max_rad);
    }
  }
  EXPECT_EQ(scope.allocations(), 0U);
  const firmware::CycleStats& stats = driven->driver.stats();
  EXPECT_EQ(stats.cycles, kCycles);
  EXPECT_EQ(stats.overruns, 0U);
  EXPECT_EQ(rig.lifecycle.state(), firmware::LifecycleState::armed);
  // Absolute deadlines: simulated time advanced by exactly one period per cycle.
  EXPECT_EQ(driven->clock.now_ns() - start_ns,
            static_cast<hal::TimeNs>(kCycles) * driven->driver.period_ns());
  EXPECT_EQ(rig.actuator.count(ActuatorCall::close), kCycles / 10'000);
  EXPECT_EQ(rig.actuator.count(ActuatorCall::stop), 0U);
}

TEST(Lockstep, OverrunsAboveTheBudgetRaiseAFaultAndStopTheMotors) {
  auto driven = std::make_unique<DrivenRig>();
  LoopRig& rig = *driven->rig;
  driven->driver.start();
  for (int cycle = 0; cycle < 10; ++cycle) {
    rig.tracker.deliver_at(0, 0, -0.1, driven->clock.now_ns());
    ASSERT_TRUE(driven->driver.step());
  }
  EXPECT_EQ(driven->driver.stats().overruns, 0U);
  driven->clock.advance_per_read_ns = 2'500'000;  // each cycle now computes 2.5 ms of a 2 ms period
  for (int cycle = 0; cycle < 6; ++cycle) {       // budget 5 per second: the 6th is too many
    ASSERT_TRUE(driven->driver.step());
  }
  EXPECT_EQ(driven->driver.stats().overruns, 6U);
  EXPECT_GE(driven->driver.stats().missed_releases, 6U);
  EXPECT_EQ(rig.lifecycle.state(), firmware::LifecycleState::fault);
  EXPECT_EQ(rig.lifecycle.fault_reason(), firmware::TransitionReason::overrun_budget_exceeded);
  ASSERT_TRUE(driven->driver.step());
  EXPECT_EQ(rig.actuator.last_call(), ActuatorCall::stop);
}

TEST(Lockstep, FewOverrunsWithinTheBudgetAreCountedButTolerated) {
  auto driven = std::make_unique<DrivenRig>();
  LoopRig& rig = *driven->rig;
  driven->driver.start();
  for (int second = 0; second < 3; ++second) {
    for (int cycle = 0; cycle < 500; ++cycle) {
      driven->clock.advance_per_read_ns = cycle < 5 ? 2'500'000 : 0;
      ASSERT_TRUE(driven->driver.step());
    }
  }
  EXPECT_EQ(driven->driver.stats().overruns, 15U);
  EXPECT_EQ(rig.lifecycle.state(), firmware::LifecycleState::armed);
}

// The counter handctl --count-allocations and handsim hand to the driver:
// read on the driver's thread at start() and after every cycle.
std::uint64_t g_fake_allocations = 0;
std::uint64_t fake_thread_allocations() noexcept {
  return g_fake_allocations;
}

TEST(Lockstep, AllocationsAfterArmingAreCountedFromStartToTheLastCycle) {
  auto rig = std::make_unique<LoopRig>();
  ManualClock clock;
  firmware::PeriodicDriver driver(clock, rig->loop, rig->lifecycle, *rig->log, 500.0, 5,
                                  {nullptr, &fake_thread_allocations});
  g_fake_allocations = 40;  // configuration time: not counted
  driver.start();
  ASSERT_TRUE(driver.step());
  EXPECT_TRUE(driver.stats().allocations_counted);
  EXPECT_EQ(driver.stats().allocations_after_arm, 0U);
  g_fake_allocations += 3;  // something on the RT thread allocated
  ASSERT_TRUE(driver.step());
  EXPECT_EQ(driver.stats().allocations_after_arm, 3U);
}

TEST(Lockstep, WithoutACounterAllocationsAreNotCounted) {
  auto driven = std::make_unique<DrivenRig>();
  driven->driver.start();
  ASSERT_TRUE(driven->driver.step());
  EXPECT_FALSE(driven->driver.stats().allocations_counted);
}

}  // namespace
