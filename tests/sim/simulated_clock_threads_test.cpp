// Threaded lockstep: the firmware loop sleeps on its own thread until the
// runner advances simulated time to its deadline.
#include <gtest/gtest.h>

#include <atomic>
#include <thread>

#include "sim/simulated_clock.hpp"

namespace {

TEST(SimulatedClockThreads, LoopThreadRunsOneCyclePerAdvance) {
  sim::SimulatedClock clock(0, sim::LockstepMode::threaded);
  constexpr hal::TimeNs kPeriod = 1'000'000;
  std::atomic<int> cycles{0};
  std::atomic<hal::TimeNs> last_cycle_time{-1};
  std::thread loop([&] {
    hal::TimeNs deadline = 0;
    for (;;) {
      last_cycle_time.store(clock.now_ns());
      cycles.fetch_add(1);
      deadline += kPeriod;
      if (clock.sleep_until_ns(deadline) != hal::Status::ok) {
        return;
      }
    }
  });
  for (int i = 0; i < 100; ++i) {
    const hal::TimeNs deadline = clock.wait_for_sleeper();
    // The cycle that just ended ran at the current simulated time.
    EXPECT_EQ(last_cycle_time.load(), clock.now_ns());
    EXPECT_EQ(cycles.load(), i + 1);
    clock.advance_to_ns(deadline);
  }
  clock.wait_for_sleeper();
  clock.release();
  loop.join();
  EXPECT_EQ(cycles.load(), 101);
  EXPECT_EQ(clock.now_ns(), 100 * kPeriod);
}

TEST(SimulatedClockThreads, ReleaseWakesASleeperWithClosed) {
  sim::SimulatedClock clock(0, sim::LockstepMode::threaded);
  std::atomic<int> result{-1};
  std::thread loop([&] { result.store(static_cast<int>(clock.sleep_until_ns(1'000'000'000))); });
  clock.wait_for_sleeper();
  clock.release();
  loop.join();
  EXPECT_EQ(result.load(), static_cast<int>(hal::Status::closed));
  EXPECT_EQ(clock.now_ns(), 0);
}

}  // namespace
