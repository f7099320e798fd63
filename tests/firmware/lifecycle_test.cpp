// Lifecycle: legal order, refused transitions, the latched fault, logging.
#include "firmware/lifecycle.hpp"

#include <gtest/gtest.h>

#include <array>
#include <memory>

namespace {

using firmware::LifecycleState;
using firmware::TransitionReason;

class LifecycleTest : public ::testing::Test {
 protected:
  std::unique_ptr<firmware::LogRing> log = std::make_unique<firmware::LogRing>();
  firmware::Lifecycle lifecycle{*log};

  std::size_t drain(std::array<firmware::LogRecord, 64>& records) { return log->drain(records); }
};

TEST_F(LifecycleTest, StartsUnconfiguredAndArmsOnlyAfterConfiguration) {
  EXPECT_EQ(lifecycle.state(), LifecycleState::unconfigured);
  EXPECT_FALSE(lifecycle.arm(1));
  EXPECT_EQ(lifecycle.state(), LifecycleState::unconfigured);
  EXPECT_TRUE(lifecycle.configure(2));
  EXPECT_TRUE(lifecycle.arm(3));
  EXPECT_EQ(lifecycle.state(), LifecycleState::armed);
  EXPECT_TRUE(lifecycle.disarm(4));
  EXPECT_EQ(lifecycle.state(), LifecycleState::configured);
}

TEST_F(LifecycleTest, FaultIsLatchedUntilExplicitlyCleared) {
  lifecycle.configure(1);
  lifecycle.arm(2);
  EXPECT_TRUE(lifecycle.raise_fault(3, TransitionReason::actuator_bus_fault));
  EXPECT_EQ(lifecycle.state(), LifecycleState::fault);
  EXPECT_FALSE(lifecycle.arm(4));
  EXPECT_FALSE(lifecycle.disarm(5));
  EXPECT_FALSE(lifecycle.configure(6));
  EXPECT_EQ(lifecycle.state(), LifecycleState::fault);
  // A second fault does not overwrite the first reason.
  EXPECT_FALSE(lifecycle.raise_fault(7, TransitionReason::overrun_budget_exceeded));
  EXPECT_EQ(lifecycle.fault_reason(), TransitionReason::actuator_bus_fault);

  EXPECT_TRUE(lifecycle.clear_fault(8));
  EXPECT_EQ(lifecycle.state(), LifecycleState::configured);  // re-arming is a separate step
  EXPECT_TRUE(lifecycle.arm(9));
}

TEST_F(LifecycleTest, ClearFaultOutsideFaultIsRefused) {
  lifecycle.configure(1);
  EXPECT_FALSE(lifecycle.clear_fault(2));
  EXPECT_EQ(lifecycle.state(), LifecycleState::configured);
}

TEST_F(LifecycleTest, ShutDownIsFinal) {
  lifecycle.configure(1);
  lifecycle.arm(2);
  EXPECT_TRUE(lifecycle.shut_down(3));
  EXPECT_EQ(lifecycle.state(), LifecycleState::shut_down);
  EXPECT_FALSE(lifecycle.arm(4));
  EXPECT_FALSE(lifecycle.raise_fault(5, TransitionReason::user_stop));
  EXPECT_FALSE(lifecycle.shut_down(6));
}

TEST_F(LifecycleTest, EveryTransitionIsLoggedWithItsReason) {
  lifecycle.configure(10);
  lifecycle.arm(20);
  lifecycle.raise_fault(30, TransitionReason::actuator_not_answering);
  lifecycle.arm(40);  // refused
  std::array<firmware::LogRecord, 64> records{};
  ASSERT_EQ(drain(records), 4U);
  EXPECT_EQ(records[0].event, firmware::LogEvent::lifecycle_transition);
  EXPECT_EQ(records[0].time_ns, 10);
  EXPECT_EQ(records[2].event, firmware::LogEvent::lifecycle_transition);
  EXPECT_EQ(static_cast<LifecycleState>(static_cast<int>(records[2].args[0])),
            LifecycleState::armed);
  EXPECT_EQ(static_cast<LifecycleState>(static_cast<int>(records[2].args[1])),
            LifecycleState::fault);
  EXPECT_EQ(static_cast<TransitionReason>(static_cast<int>(records[2].args[2])),
            TransitionReason::actuator_not_answering);
  EXPECT_EQ(records[3].event, firmware::LogEvent::lifecycle_refused);

  std::array<char, 160> line{};
  firmware::format_log_record(records[2], line);
  EXPECT_STREQ(line.data(),
               "0.000000 lifecycle_transition armed -> fault reason=actuator_not_answering");
}

}  // namespace
