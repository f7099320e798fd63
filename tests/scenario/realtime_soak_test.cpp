// The soak's one-minute version on the real clock and threads
// (models/scenarios/soak_one_minute.yaml, issue 18): repeated grasp cycles
// for 60 s of armed time; the process's resident memory (sampled each second
// from /proc/self/statm) grows at most 1 MiB after the first 20 s, and the
// RT thread allocates nothing after arming. Latency, overruns and planner
// throughput are printed, not judged: on a shared CI machine they measure
// the machine (the ten-minute run's figures are in the README).
#include <gtest/gtest.h>

#include <cstdio>

#include "sim/scenario_loader.hpp"
#include "sim/session_report.hpp"
#include "sim/session_runner.hpp"
#include "test_support/allocation_counter.hpp"

namespace {

TEST(RealtimeSoak, AMinuteOfGraspCyclesWithFlatMemoryAndNoRtAllocation) {
  sim::SessionOptions options;
  options.scenario =
      sim::load_scenario_file(std::string(HAND_DATA_DIR) + "/scenarios/soak_one_minute.yaml");
  options.thread_allocations = &test_support::thread_allocation_count;
  const sim::SessionResult result = sim::run_realtime_session(options);
  const std::string summary = sim::summary_text(result);

  EXPECT_GE(result.simulated_s, 59.0) << summary;
  EXPECT_GT(result.cycles, static_cast<std::uint64_t>(0.9 * result.rate_hz * 59.0)) << summary;
  ASSERT_TRUE(result.allocations_after_arm.has_value());
  EXPECT_EQ(*result.allocations_after_arm, 0U) << summary;
  // One sample a second, and the growth after the warm-up within 1 MiB.
  EXPECT_GE(result.monitor.memory.size(), 55U);
  ASSERT_TRUE(result.monitor.rss_growth_after_warm_up_kib.has_value());
  EXPECT_LE(*result.monitor.rss_growth_after_warm_up_kib, 1024.0) << summary;
  EXPECT_GE(result.grasps_executed, 1U) << summary;
  std::printf("%s", summary.c_str());
}

}  // namespace
