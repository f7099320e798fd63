// handsim's realtime mode: the default session for a few seconds on the real
// monotonic clock (RT loop and planner on their own threads, devices stepped
// at wall time). It runs, cycles at the configured rate and stops cleanly.
// About 9 s of wall time: the devices come up and the loop arms 6 s into the
// session, as in lockstep.
#include <gtest/gtest.h>

#include "sim/session_report.hpp"
#include "sim/session_runner.hpp"
#include "test_support/allocation_counter.hpp"

namespace {

TEST(RealtimeSession, CyclesAtTheConfiguredRateOnTheRealClockAndStopsCleanly) {
  sim::SessionOptions options;
  options.scenario = sim::default_scenario();
  options.scenario.duration_s = 3.0;
  options.scenario.user.lift = false;
  options.thread_allocations = &test_support::thread_allocation_count;
  const sim::SessionResult result = sim::run_realtime_session(options);
  const std::string summary = sim::summary_text(result);

  EXPECT_EQ(result.mode, "realtime");
  // Armed until the user was done (grasp closed) or the duration ran out.
  EXPECT_GT(result.simulated_s, 1.0) << summary;
  EXPECT_LT(result.simulated_s, options.scenario.duration_s + 0.1) << summary;
  // Best effort on a shared machine: a few late cycles are skipped, not made
  // up, so the rate may sag a little but never exceed the configured one.
  EXPECT_GT(result.measured_rate_hz, 0.9 * result.rate_hz) << summary;
  EXPECT_LT(result.measured_rate_hz, 1.01 * result.rate_hz) << summary;
  // Every release point of the armed time was run or counted as missed.
  EXPECT_GE(result.cycles + result.missed_releases,
            static_cast<std::uint64_t>(0.98 * result.rate_hz * result.simulated_s))
      << summary;
  EXPECT_GT(result.latency_us_p99, 0.0) << "wake-up latency is measured on the real clock";
  // The simulated devices ran beside the loop: tracker records and CAN replies arrived.
  EXPECT_GT(result.tracker_records, 100U) << summary;
  EXPECT_GT(result.can_frames_rx, 1000U) << summary;
  EXPECT_GT(result.planner_slices, 0U) << summary;
  // The RT thread's allocations after arming are counted on that thread.
  ASSERT_TRUE(result.allocations_after_arm.has_value());
  EXPECT_EQ(*result.allocations_after_arm, 0U);
  EXPECT_FALSE(result.lifecycle.empty());
}

}  // namespace
