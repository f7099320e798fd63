// The soak run: 10 simulated minutes of approach / close / lift / open
// cycles (models/scenarios/soak_ten_minutes.yaml) with zero allocations in
// the RT cycles after arming and no overruns on the loop's clock. Takes a
// few minutes of wall time, hence its own label.
#include <gtest/gtest.h>

#include "sim/scenario_loader.hpp"
#include "sim/session_report.hpp"
#include "sim/session_runner.hpp"
#include "test_support/allocation_counter.hpp"

namespace {

TEST(Soak, TenSimulatedMinutesOfGraspCyclesWithoutAllocationOrOverrun) {
  sim::SessionOptions options;
  options.scenario =
      sim::load_scenario_file(std::string(HAND_DATA_DIR) + "/scenarios/soak_ten_minutes.yaml");
  options.thread_allocations = &test_support::thread_allocation_count;
  sim::SessionResult result = sim::run_lockstep_session(options);
  EXPECT_TRUE(sim::check_expectations(options.scenario.expect, result))
      << sim::summary_text(result);
  EXPECT_GE(result.simulated_s, 599.0);
  EXPECT_GE(result.cycles, 299'000U);
  ASSERT_TRUE(result.allocations_after_arm.has_value());
  EXPECT_EQ(*result.allocations_after_arm, 0U);
  EXPECT_EQ(result.overruns, 0U);
  EXPECT_EQ(result.lifecycle, "armed");
  EXPECT_GE(result.grasps_executed, 20U);
  std::printf("%s", sim::summary_text(result).c_str());
}

}  // namespace
