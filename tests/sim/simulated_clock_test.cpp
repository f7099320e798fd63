// Simulated time for lockstep runs: only the runner moves it.
#include "sim/simulated_clock.hpp"

#include <gtest/gtest.h>

namespace {

TEST(SimulatedClock, StartsAtTheGivenTimeAndOnlyMovesForward) {
  sim::SimulatedClock clock(5000);
  EXPECT_EQ(clock.now_ns(), 5000);
  clock.advance_to_ns(7000);
  clock.advance_to_ns(6000);
  EXPECT_EQ(clock.now_ns(), 7000);
  clock.advance_by_ns(1000);
  EXPECT_EQ(clock.now_ns(), 8000);
}

TEST(SimulatedClock, ManualSleepRecordsTheDeadlineAndReturnsAtOnce) {
  sim::SimulatedClock clock;
  EXPECT_EQ(clock.requested_deadline_ns(), sim::SimulatedClock::kNoDeadline);
  EXPECT_EQ(clock.sleep_until_ns(1'000'000), hal::Status::ok);
  EXPECT_EQ(clock.now_ns(), 0) << "a manual sleep never moves time";
  EXPECT_EQ(clock.requested_deadline_ns(), 1'000'000);
  clock.advance_to_ns(clock.requested_deadline_ns());
  EXPECT_EQ(clock.now_ns(), 1'000'000);
  EXPECT_EQ(clock.requested_deadline_ns(), sim::SimulatedClock::kNoDeadline);
}

TEST(SimulatedClock, ManualLockstepLoopRunsCyclesAtTheRequestedPeriod) {
  sim::SimulatedClock clock;
  constexpr hal::TimeNs kPeriod = 2'000'000;
  int cycles = 0;
  while (clock.now_ns() < 1'000'000'000) {
    ++cycles;  // the firmware's cycle
    clock.sleep_until_ns(clock.now_ns() + kPeriod);
    clock.advance_to_ns(clock.requested_deadline_ns());
  }
  EXPECT_EQ(cycles, 500);
  EXPECT_EQ(clock.sleeps(), 500u);
}

}  // namespace
