// The default handsim session (Barrett on the cylinder from above) in
// lockstep: it grasps and holds, the RT cycles allocate nothing after arming,
// and the run is deterministic for a seed: two runs write the same report
// apart from what is measured on the host's clock.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "sim/scenario_loader.hpp"
#include "sim/session_report.hpp"
#include "sim/session_runner.hpp"
#include "test_support/allocation_counter.hpp"

namespace {

sim::SessionResult run(const sim::Scenario& scenario) {
  sim::SessionOptions options;
  options.scenario = scenario;
  options.thread_allocations = &test_support::thread_allocation_count;
  return sim::run_lockstep_session(options);
}

TEST(DefaultScenario, GraspsAndHoldsWithoutAllocatingAfterArming) {
  const sim::Scenario scenario = sim::default_scenario();
  sim::SessionResult result = run(scenario);
  EXPECT_TRUE(sim::check_expectations(scenario.expect, result)) << sim::summary_text(result);
  EXPECT_TRUE(result.grasp_held);
  ASSERT_TRUE(result.lift_test.has_value());
  EXPECT_LT(result.lift_test->max_displacement_m, 0.02);
  ASSERT_TRUE(result.allocations_after_arm.has_value());
  EXPECT_EQ(*result.allocations_after_arm, 0U);
  EXPECT_EQ(result.lifecycle, "armed");
  EXPECT_EQ(result.interaction, "holding");
  EXPECT_GT(result.tracker_records, 100U);
  EXPECT_EQ(result.tracker_resyncs, 0U);
  EXPECT_GT(result.can_frames_tx, 1000U);
  // The executed posture is where the planner's closing put the fingers:
  // the emulated fingers stopped on the object, not in free space.
  ASSERT_EQ(result.executed_dofs_rad.size(), result.planned_closed_dofs_rad.size());
  for (std::size_t dof = 0; dof < result.executed_dofs_rad.size(); ++dof) {
    EXPECT_NEAR(result.executed_dofs_rad[dof], result.planned_closed_dofs_rad[dof], 0.05) << dof;
  }
}

TEST(DefaultScenario, SameSeedGivesTheSameSession) {
  sim::Scenario scenario = sim::default_scenario();
  scenario.user.lift = false;
  const sim::SessionResult first = run(scenario);
  const sim::SessionResult second = run(scenario);
  ASSERT_TRUE(first.time_to_close_s.has_value());
  EXPECT_EQ(first.time_to_close_s, second.time_to_close_s);
  EXPECT_EQ(first.time_to_first_preshape_s, second.time_to_first_preshape_s);
  EXPECT_EQ(first.epsilon, second.epsilon);
  EXPECT_EQ(first.cycles, second.cycles);
  EXPECT_EQ(first.can_frames_tx, second.can_frames_tx);
  EXPECT_EQ(first.executed_dofs_rad, second.executed_dofs_rad);
  EXPECT_EQ(first.stage1_steps, second.stage1_steps);
}

// What is measured on the host: wall time, the cycles' compute, the
// process's resident memory (the second run starts with the first's heap).
nlohmann::json without_host_times(const sim::SessionResult& result) {
  nlohmann::json report = nlohmann::json::parse(sim::report_json(result));
  report.erase("wall_s");
  report.erase("memory");
  report["rt"].erase("compute_ns");
  report["rt"].erase("compute_over_period");
  return report;
}

TEST(DefaultScenario, TwoLockstepRunsWriteTheSameReportApartFromHostTimes) {
  const sim::Scenario scenario = sim::default_scenario();
  const sim::SessionResult first = run(scenario);
  const sim::SessionResult second = run(scenario);
  const nlohmann::json first_report = without_host_times(first);
  const nlohmann::json second_report = without_host_times(second);
  EXPECT_EQ(first_report, second_report) << nlohmann::json::diff(first_report, second_report);
  // The RT loop ran on the real PeriodicDriver, on the simulated clock.
  EXPECT_GT(first.cycles, 1000U);
  EXPECT_EQ(first_report["rt"]["wake_latency_ns"]["max"], 0);
  EXPECT_EQ(first_report["planner"]["mode"], "lockstep");
  EXPECT_TRUE(first.grasp_held);
}

}  // namespace
