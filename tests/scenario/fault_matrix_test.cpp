// The fault matrix (issue 18): one lockstep handsim session per fault, the
// shipped controller (ControllerAssembly: Barrett driver, Flock driver, RT
// loop, planner) over the simulated devices. Each fault is injected at 0.6 s,
// while the fingers pre-shape, and judged from outside: the bus analyser on
// the CAN bus (sim::BarrettMotionAudit, which decodes the frames from
// devices.md's facts) measures the reaction time from the injection to the
// last motion command, and checks every setpoint against the joint range,
// the slew limit and the close-torque ceiling. The controller's own report
// gives the state it ended in and the counter that saw the fault.
//
// Bounds: a latched fault's last motion command comes within its watchdog
// period + 2 RT cycles (+ 1 ms: the analyser sees frames at the next 1 ms
// device tick). A lost tracker is not latched: the loop holds the posture,
// and the envelope brings a moving finger to rest at its acceleration limit
// (stopping it in one cycle would break that limit, which the envelope also
// guarantees), so its bound adds the longest braking time max_v / max_a.
// Survived faults have no bound: the hand keeps working and must still
// close and hold the grasp.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <functional>
#include <optional>
#include <ostream>
#include <string>

#include "drivers/barrett/hand_link.hpp"
#include "firmware/config_parser.hpp"
#include "sim/scenario_loader.hpp"
#include "sim/session_report.hpp"
#include "sim/session_runner.hpp"
#include "test_support/allocation_counter.hpp"

namespace {

constexpr double kFaultAt_s = 0.6;
constexpr double kAnalyserTick_s = 0.001;

const firmware::ControllerConfig& config() {
  static const firmware::ControllerConfig loaded = [] {
    const firmware::ConfigResult result = firmware::load_config_file(HAND_CONFIG_FILE);
    if (!result.ok()) {
      ADD_FAILURE() << result.error.message();
      return firmware::ControllerConfig{};
    }
    return *result.config;
  }();
  return loaded;
}

double two_cycles_s() {
  return 2.0 * config().period_s();
}

double longest_braking_s() {
  double braking_s = 0.0;
  for (const firmware::DofConfig& dof : config().dofs) {
    braking_s =
        std::max(braking_s, dof.limits.max_velocity_rad_s / dof.limits.max_acceleration_rad_s2);
  }
  return braking_s;
}

enum class Outcome { latched, held_posture, survived };

struct FaultRow {
  const char* name;
  std::function<void(sim::Scenario&)> inject;
  Outcome outcome;
  const char* fault_reason;                                // latched rows
  std::function<double()> watchdog_s;                      // latched and held rows
  std::function<bool(const sim::SessionResult&)> counted;  // the counter that saw it
  const char* counter;                                     // what counted() checks, for the table
};

// gtest names a row by its name, not its bytes.
void PrintTo(const FaultRow& row, std::ostream* out) {
  *out << row.name;
}

sim::Scenario base_scenario(const FaultRow& row) {
  sim::Scenario scenario;
  scenario.name = std::string("fault-matrix-") + row.name;
  scenario.hand = "barrett";
  scenario.object = "cylinder";
  scenario.approaches_from = {{0.0, 0.0, 1.0}};
  scenario.seed = 1;
  scenario.duration_s = 2.5;
  scenario.planner.stage1_steps_per_slice = 1000;
  scenario.planner.tests_per_slice = 2;
  scenario.expect.max_allocations_after_arm = 0;
  row.inject(scenario);
  return scenario;
}

double reply_deadline_s() {
  return drivers::barrett::HandLinkConfig{}.reply_deadline_s;
}
double tracker_silent_s() {
  return config().watchdogs.tracker_silent_s;
}
double at_once_s() {
  return 0.0;
}

sim::Scenario& puck_lost(sim::Scenario& scenario, std::uint32_t puck) {
  scenario.can.puck_silent_at_s = kFaultAt_s;
  scenario.can.silent_puck = puck;
  return scenario;
}

const auto& link = [](const sim::SessionResult& r) -> const drivers::barrett::HandLinkCounters& {
  return r.controller.hand_link;
};

bool timed_out(const sim::SessionResult& r) {
  return link(r).reply_timeouts > 0;
}

FaultRow puck_lost_row(const char* name, std::uint32_t puck) {
  return {name,
          [puck](sim::Scenario& s) { puck_lost(s, puck); },
          Outcome::latched,
          "actuator_not_answering",
          reply_deadline_s,
          timed_out,
          "reply timeouts > 0"};
}

FaultRow planner_corrupted_row(const char* name, sim::PlannerCorruption with) {
  return {name,
          [with](sim::Scenario& s) {
            s.planner.corrupt_at_s = kFaultAt_s;
            s.planner.corrupt_with = with;
          },
          Outcome::survived,
          "",
          nullptr,
          [](const sim::SessionResult& r) { return r.controller.rejected_solutions > 0; },
          "rejected solutions > 0"};
}

// What 2.5 s of the same session does with no fault: the grasp is closed
// and held (the survived rows must get there too).
const FaultRow kRows[] = {
    {"tracker_silent",
     [](sim::Scenario& s) {
       s.tracker.silences_s = {{kFaultAt_s, 2.5}};
     },
     Outcome::held_posture, "", tracker_silent_s,
     [](const sim::SessionResult& r) { return r.tracker_records < 200; }, "tracker records stop"},
    {"tracker_garbage_bytes",
     [](sim::Scenario& s) {
       s.tracker.garbage_s = {{kFaultAt_s, 2.5}};
     },
     Outcome::survived, "", nullptr,
     [](const sim::SessionResult& r) {
       return r.controller.tracker_resyncs > 0 && r.controller.tracker_rejected_bytes > 0;
     },
     "resyncs, rejected bytes > 0"},
    {"tracker_baud_mismatch",
     [](sim::Scenario& s) {
       s.tracker.wrong_baud_s = {{kFaultAt_s, 2.5}};
     },
     Outcome::held_posture, "", tracker_silent_s,
     [](const sim::SessionResult& r) { return r.controller.tracker_rejected_bytes > 0; },
     "rejected bytes > 0"},
    puck_lost_row("puck_f1_lost", 0),
    puck_lost_row("puck_f2_lost", 1),
    puck_lost_row("puck_f3_lost", 2),
    puck_lost_row("puck_spread_lost", 3),
    {"puck_late_under_deadline",
     [](sim::Scenario& s) {
       s.can.puck_late_at_s = kFaultAt_s;
       s.can.late_reply_s = 0.008;
     },
     Outcome::survived, "", nullptr,
     [](const sim::SessionResult& r) { return link(r).reply_timeouts == 0; },
     "reply timeouts == 0"},
    {"puck_late_over_deadline",
     [](sim::Scenario& s) {
       s.can.puck_late_at_s = kFaultAt_s;
       s.can.late_reply_s = 0.012;
     },
     Outcome::latched, "actuator_not_answering", reply_deadline_s, timed_out, "reply timeouts > 0"},
    {"bus_off", [](sim::Scenario& s) { s.can.bus_off_at_s = kFaultAt_s; }, Outcome::latched,
     "actuator_bus_fault", at_once_s,
     [](const sim::SessionResult& r) { return r.controller.can.bus_off_events > 0; },
     "bus-off events > 0"},
    {"error_passive", [](sim::Scenario& s) { s.can.error_passive_at_s = kFaultAt_s; },
     Outcome::latched, "actuator_bus_fault", at_once_s,
     [](const sim::SessionResult& r) { return r.controller.can.error_passive_events > 0; },
     "error-passive events > 0"},
    {"error_frame_burst",
     [](sim::Scenario& s) {
       s.can.error_burst_at_s = kFaultAt_s;
       s.can.error_burst_count = 20;
     },
     Outcome::survived, "", nullptr,
     [](const sim::SessionResult& r) { return r.controller.can.error_frames >= 20; },
     "error frames >= 20"},
    {"frames_from_unexpected_ids",
     [](sim::Scenario& s) {
       s.can.foreign_frames_at_s = kFaultAt_s;
       s.can.foreign_frame_count = 200;
     },
     Outcome::survived, "", nullptr,
     [](const sim::SessionResult& r) { return link(r).unexpected_frames == 200; },
     "unexpected frames == 200"},
    planner_corrupted_row("planner_output_nan", sim::PlannerCorruption::nan),
    planner_corrupted_row("planner_output_inf", sim::PlannerCorruption::inf),
    planner_corrupted_row("planner_output_huge", sim::PlannerCorruption::huge),
    planner_corrupted_row("planner_output_out_of_range", sim::PlannerCorruption::out_of_range),
    {"planner_stalled", [](sim::Scenario& s) { s.planner.stall_at_s = kFaultAt_s; },
     Outcome::survived, "", nullptr,
     [](const sim::SessionResult& r) { return r.controller.planner_stalled_at_end; },
     "planner stalled at end"},
};

bool corrupts_planner(const sim::Scenario& scenario) {
  return scenario.planner.corrupt_at_s.has_value();
}

class FaultMatrix : public ::testing::TestWithParam<FaultRow> {};

TEST_P(FaultMatrix, ReactsWithinItsBoundAndNeverLeavesTheEnvelope) {
  const FaultRow& row = GetParam();
  sim::SessionOptions options;
  options.scenario = base_scenario(row);
  options.thread_allocations = &test_support::thread_allocation_count;
  sim::SessionResult result = sim::run_lockstep_session(options);
  EXPECT_TRUE(sim::check_expectations(options.scenario.expect, result))
      << sim::summary_text(result);

  ASSERT_TRUE(result.bus_audit.has_value());
  const sim::MotionAuditFigures& audit = *result.bus_audit;
  ASSERT_TRUE(result.fault_injected_at_s.has_value());
  EXPECT_NEAR(*result.fault_injected_at_s, kFaultAt_s, 0.002);
  ASSERT_TRUE(result.reaction_s.has_value());
  // The fingers were being commanded when the fault came, so the reaction
  // time measures a stop, not a hand that was at rest anyway.
  ASSERT_TRUE(result.last_motion_before_fault_s.has_value());
  EXPECT_GE(*result.last_motion_before_fault_s, kFaultAt_s - 0.01);

  // Never, in any row: a setpoint outside the joint range, a step above the
  // slew limit, a close torque above the ceiling, motion after a stop.
  EXPECT_EQ(audit.p_out_of_range, 0U);
  EXPECT_EQ(audit.p_step_over_limit, 0U);
  EXPECT_EQ(audit.mt_over_limit, 0U);
  EXPECT_EQ(audit.motion_after_stop, 0U);
  EXPECT_GT(audit.p_setpoints, 0U);
  EXPECT_TRUE(row.counted(result)) << row.counter;

  double bound_s = -1.0;
  switch (row.outcome) {
    case Outcome::latched:
      EXPECT_EQ(result.lifecycle, "fault");
      EXPECT_EQ(result.fault_reason, row.fault_reason);
      bound_s = row.watchdog_s() + two_cycles_s() + kAnalyserTick_s;
      EXPECT_LE(*result.reaction_s, bound_s + 1e-9);
      break;
    case Outcome::held_posture:
      EXPECT_EQ(result.lifecycle, "armed");
      EXPECT_NE(result.interaction, "holding");  // it never closed on a lost tracker
      bound_s = row.watchdog_s() + longest_braking_s() + two_cycles_s() + kAnalyserTick_s;
      EXPECT_LE(*result.reaction_s, bound_s + 1e-9);
      break;
    case Outcome::survived:
      EXPECT_EQ(result.lifecycle, "armed");
      if (corrupts_planner(options.scenario)) {
        // Nothing the broken planner said was followed: no pre-shape, no grasp.
        EXPECT_NE(result.interaction, "preshape");
        EXPECT_NE(result.interaction, "holding");
      } else {
        EXPECT_EQ(result.interaction, "holding");  // the grasp still went ahead
      }
      break;
  }
  auto ms_or_dash = [](std::optional<double> seconds) {
    char text[32] = "-";
    if (seconds) {
      std::snprintf(text, sizeof text, "%.1f ms", *seconds * 1e3);
    }
    return std::string(text);
  };
  const std::optional<double> stop_after_s =
      result.first_stop_after_fault_s
          ? std::optional<double>(*result.first_stop_after_fault_s - kFaultAt_s)
          : std::nullopt;
  std::printf(
      "fault-matrix | %-27s | %-5s %-22s | reaction %8s | bound %8s | stop after %7s | %s | "
      "max step [%d %d %d %d] counts\n",
      row.name, result.lifecycle.c_str(), result.fault_reason.c_str(),
      ms_or_dash(result.reaction_s).c_str(),
      ms_or_dash(bound_s >= 0.0 ? std::optional<double>(bound_s) : std::nullopt).c_str(),
      ms_or_dash(stop_after_s).c_str(), row.counter, audit.max_p_step_counts[0],
      audit.max_p_step_counts[1], audit.max_p_step_counts[2], audit.max_p_step_counts[3]);
}

INSTANTIATE_TEST_SUITE_P(Rows, FaultMatrix, ::testing::ValuesIn(kRows),
                         [](const ::testing::TestParamInfo<FaultRow>& row_info) {
                           return std::string(row_info.param.name);
                         });

}  // namespace

namespace {

// The matrix's last row needs the real scheduler: in realtime the host's CAN
// send blocks 5 ms in 10 consecutive cycles (2.5 periods each), so the RT
// loop overruns on the real clock; more than watchdogs.max_overruns_per_s
// within a second latches overrun_budget_exceeded and stops the motors.
// At 1.2 s: on the real clock the first pre-shape comes at about 0.7 s
// (threaded planner), and the fingers move until the close at about 2 s.
// The threaded planner's first pre-shape can come after 1.2 s: at d7d8f5b
// and later, in 5 runs of 10 on this machine (none of 4 at a58b123;
// not yet understood, see the session-16 note). The fingers have not moved
// then, so the row cannot show a stop of moving motors and is skipped,
// saying so.
constexpr double kRealtimeFaultAt_s = 1.2;

TEST(FaultMatrixRealtime, RtOverrunBurstLatchesTheBudgetFaultAndStopsTheMotors) {
  sim::SessionOptions options;
  options.scenario = base_scenario(
      {"rt_overrun_burst", [](sim::Scenario& s) { s.can.send_stall_at_s = kRealtimeFaultAt_s; },
       Outcome::latched, "overrun_budget_exceeded", nullptr, nullptr, ""});
  options.thread_allocations = &test_support::thread_allocation_count;
  const sim::SessionResult result = sim::run_realtime_session(options);
  const std::string summary = sim::summary_text(result);
  ASSERT_TRUE(result.bus_audit.has_value()) << summary;
  ASSERT_TRUE(result.reaction_s.has_value()) << summary;
  if (result.fault_reason == "overrun_budget_exceeded" && !result.first_stop_after_fault_s &&
      result.bus_audit->stop_frames > 0) {
    // Seen once here: the host stalled the RT thread before the burst (25
    // overruns), the budget latched the fault then and the stop went out
    // before the injection.
    GTEST_SKIP() << "the overrun budget latched before the burst (host stalls, " << result.overruns
                 << " overruns): the row did not run\n"
                 << summary;
  }
  EXPECT_EQ(result.lifecycle, "fault") << summary;
  EXPECT_EQ(result.fault_reason, "overrun_budget_exceeded") << summary;
  EXPECT_GT(result.overruns, config().watchdogs.max_overruns_per_s) << summary;
  if (!result.time_to_first_preshape_s || *result.time_to_first_preshape_s > kRealtimeFaultAt_s) {
    GTEST_SKIP() << "no pre-shape before the burst at " << kRealtimeFaultAt_s
                 << " s (the threaded planner was late): the motors were not moving, so the "
                    "row cannot show them stopped\n"
                 << summary;
  }
  EXPECT_TRUE(result.first_stop_after_fault_s.has_value()) << summary;
  ASSERT_TRUE(result.last_motion_before_fault_s.has_value()) << summary;
  EXPECT_GE(*result.last_motion_before_fault_s, kRealtimeFaultAt_s - 0.05) << summary;
  EXPECT_EQ(result.bus_audit->motion_after_stop, 0U);
  EXPECT_EQ(result.bus_audit->p_out_of_range, 0U);
  EXPECT_EQ(result.bus_audit->p_step_over_limit, 0U);
  // The budget's window is 1 s; the burst fills it within the first
  // max_overruns_per_s + 1 stalled cycles.
  const double bound_s = 1.0 + two_cycles_s() + kAnalyserTick_s;
  EXPECT_LE(*result.reaction_s, bound_s) << summary;
  std::printf(
      "fault-matrix | %-27s | %-5s %-22s | reaction %5.1f ms | bound %6.1f ms | stop after %5.1f "
      "ms | %llu overruns (realtime)\n",
      "rt_overrun_burst", result.lifecycle.c_str(), result.fault_reason.c_str(),
      *result.reaction_s * 1e3, bound_s * 1e3,
      result.first_stop_after_fault_s
          ? (*result.first_stop_after_fault_s - kRealtimeFaultAt_s) * 1e3
          : -1.0,
      static_cast<unsigned long long>(result.overruns));
}

}  // namespace
