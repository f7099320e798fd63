// The controller composition on real threads: ControllerSession runs the RT
// loop (PeriodicDriver on the rt_loop thread, real clock) against port
// doubles, and the planner threads come from the thread table through
// ThreadTableExecutor. The planner is planner/online's real pipeline
// (OnlinePlanner: lock-free lanes, ranking, snapshot publishing) over
// scripted stages, so a solution is certain to appear: the test checks that
// its snapshot reaches the loop, the pre-shape is commanded, and everything
// shuts down cleanly. Runs under ThreadSanitizer (label threads).
#include <gtest/gtest.h>

#include <array>
#include <atomic>
#include <chrono>
#include <thread>

#include "doubles.hpp"
#include "drivers/linux/posix_clock.hpp"
#include "firmware/controller_session.hpp"
#include "session_doubles.hpp"

namespace {

using namespace std::chrono_literals;
using firmware_test::sample_at;
using firmware_test::ScriptedPlanner;
using firmware_test::StillWristTracker;

TEST(ControllerSessionThreads, PlannerSolutionReachesTheLoopAndThePreshapeIsSent) {
  auto rig = std::make_unique<firmware_test::SessionOnDoubles>(sample_at(0.2, 0.0, 0.05));
  auto& [config, clock, log, lifecycle, tracker, commands, actuator, planner, session] = *rig;
  ASSERT_EQ(lifecycle.state(), firmware::LifecycleState::configured);

  firmware::RtSetupReport report;  // this machine may refuse SCHED_FIFO: best effort
  ASSERT_TRUE(session.arm(/*best_effort=*/true, report));
  ASSERT_EQ(lifecycle.state(), firmware::LifecycleState::armed);

  bool saw_preshape = false;
  firmware::ControlTelemetry last{};
  const auto deadline = std::chrono::steady_clock::now() + 30s;  // TSan is slow
  while (std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(10ms);
    if (const firmware::ControlTelemetry* telemetry = session.telemetry_box().read()) {
      last = *telemetry;
      if (last.interaction == firmware::InteractionState::preshape && last.has_selection) {
        saw_preshape = true;
        break;
      }
    }
  }
  // The spread moves first (opening-first order, 0.01 rad per cycle), then
  // the fingers: give the slew-limited pre-shape half a second.
  std::this_thread::sleep_for(500ms);

  const auto stop_started = std::chrono::steady_clock::now();
  session.stop();
  const auto stop_time = std::chrono::steady_clock::now() - stop_started;

  EXPECT_TRUE(saw_preshape) << "interaction " << firmware::to_string(last.interaction)
                            << ", solutions seen " << last.solution_count;
  EXPECT_TRUE(last.planner_seen);
  EXPECT_FALSE(last.planner_stalled);
  EXPECT_GT(last.solution_count, 0U);
  EXPECT_EQ(lifecycle.state(), firmware::LifecycleState::armed) << "no fault on the way";
  // The pre-shape went to the motors: position targets off the open posture
  // (0 rad for every DOF) towards the selected solution.
  EXPECT_GT(actuator.count(firmware_test::ActuatorCall::position), 0U);
  double largest_target_rad = 0.0;
  for (std::size_t dof = 0; dof < 4; ++dof) {
    largest_target_rad = std::max(largest_target_rad, actuator.last_targets[dof]);
  }
  EXPECT_GT(largest_target_rad, 0.01);
  // The planner saw the wrist through the box and accepted grasps.
  const planner::online::PlannerCountersSnapshot counters = planner.pipeline().counters();
  EXPECT_GE(counters.retargets, 1U);
  EXPECT_GT(counters.stage2_accepted, 0U);
  EXPECT_FALSE(planner.pipeline().running());
  EXPECT_LT(stop_time, 5s);
  EXPECT_GT(session.cycle_stats().cycles, 10U);
}

TEST(ControllerSessionThreads, StopBeforeArmIsHarmlessAndStopIsIdempotent) {
  auto rig = std::make_unique<firmware_test::SessionOnDoubles>(sample_at(0.2, 0.0, 0.0));
  auto& [config, clock, log, lifecycle, tracker, commands, actuator, planner, session] = *rig;
  session.stop();
  firmware::RtSetupReport report;
  ASSERT_TRUE(session.arm(true, report));
  std::this_thread::sleep_for(50ms);
  session.stop();
  session.stop();
  EXPECT_FALSE(planner.pipeline().running());
}

}  // namespace
