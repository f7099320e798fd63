// Report, summary and expectations of a session; see the header.
#include "sim/session_report.hpp"

#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <numbers>

#include "optional_json.hpp"

namespace sim {

namespace {

using detail::optional_json;

std::string format(const char* pattern, double value) {
  char text[64];
  std::snprintf(text, sizeof text, pattern, value);
  return text;
}

std::string seconds_or_never(const std::optional<double>& value) {
  return value ? format("%.2f s", *value) : std::string("never");
}

}  // namespace

bool check_expectations(const Expectations& expect, SessionResult& result) {
  auto& failed = result.failed_expectations;
  failed.clear();
  if (expect.grasp_held && *expect.grasp_held != result.grasp_held) {
    failed.push_back(std::string("grasp_held: expected ") +
                     (*expect.grasp_held ? "true" : "false") + ", got " +
                     (result.grasp_held ? "true" : "false"));
  }
  if (expect.max_time_to_first_preshape_s &&
      (!result.time_to_first_preshape_s ||
       *result.time_to_first_preshape_s > *expect.max_time_to_first_preshape_s)) {
    failed.push_back("time_to_first_preshape_s: expected <= " +
                     format("%.2f", *expect.max_time_to_first_preshape_s) + ", got " +
                     seconds_or_never(result.time_to_first_preshape_s));
  }
  if (expect.max_time_to_close_s &&
      (!result.time_to_close_s || *result.time_to_close_s > *expect.max_time_to_close_s)) {
    failed.push_back("time_to_close_s: expected <= " + format("%.2f", *expect.max_time_to_close_s) +
                     ", got " + seconds_or_never(result.time_to_close_s));
  }
  if (expect.lifecycle && *expect.lifecycle != result.lifecycle) {
    failed.push_back("lifecycle: expected " + *expect.lifecycle + ", got " + result.lifecycle);
  }
  if (expect.fault_reason && *expect.fault_reason != result.fault_reason) {
    failed.push_back("fault_reason: expected " + *expect.fault_reason + ", got '" +
                     result.fault_reason + "'");
  }
  if (expect.min_close_refused && result.close_refused < *expect.min_close_refused) {
    failed.push_back("close_refused: expected >= " + std::to_string(*expect.min_close_refused) +
                     ", got " + std::to_string(result.close_refused));
  }
  if (expect.max_allocations_after_arm) {
    if (!result.allocations_after_arm) {
      failed.push_back("allocations_after_arm: not measured in this build");
    } else if (*result.allocations_after_arm > *expect.max_allocations_after_arm) {
      failed.push_back("allocations_after_arm: expected <= " +
                       std::to_string(*expect.max_allocations_after_arm) + ", got " +
                       std::to_string(*result.allocations_after_arm));
    }
  }
  if (expect.max_target_changes_per_s &&
      result.max_target_changes_per_s > *expect.max_target_changes_per_s) {
    failed.push_back("max_target_changes_per_s: expected <= " +
                     std::to_string(*expect.max_target_changes_per_s) + ", got " +
                     std::to_string(result.max_target_changes_per_s));
  }
  if (expect.max_overruns && result.overruns > *expect.max_overruns) {
    failed.push_back("overruns: expected <= " + std::to_string(*expect.max_overruns) + ", got " +
                     std::to_string(result.overruns));
  }
  if (expect.min_grasps_held && result.grasps_held < *expect.min_grasps_held) {
    failed.push_back("grasps_held: expected >= " + std::to_string(*expect.min_grasps_held) +
                     ", got " + std::to_string(result.grasps_held));
  }
  if (expect.min_dofs_stopped_on_object) {
    if (!result.dofs_stopped_on_object) {
      failed.push_back(
          "dofs_stopped_on_object: not measured (no lift after a close, or a hand "
          "without simulated motors)");
    } else if (*result.dofs_stopped_on_object < *expect.min_dofs_stopped_on_object) {
      failed.push_back("dofs_stopped_on_object: expected >= " +
                       std::to_string(*expect.min_dofs_stopped_on_object) + ", got " +
                       std::to_string(*result.dofs_stopped_on_object));
    }
  }
  auto exact = [&](const char* name, const std::optional<std::uint64_t>& expected,
                   std::uint64_t got) {
    if (expected && *expected != got) {
      failed.push_back(std::string(name) + ": expected " + std::to_string(*expected) + ", got " +
                       std::to_string(got));
    }
  };
  exact("recoveries", expect.recoveries, result.controller.recoveries);
  exact("recoveries_refused", expect.recoveries_refused, result.controller.recoveries_refused);
  if (expect.max_reaction_s) {
    if (!result.reaction_s) {
      failed.push_back("reaction_s: not measured (no fault injected, or a hand without CAN)");
    } else if (*result.reaction_s > *expect.max_reaction_s) {
      failed.push_back("reaction_s: expected <= " + format("%.3f", *expect.max_reaction_s) +
                       ", got " + format("%.3f", *result.reaction_s));
    }
  }
  if (expect.max_rss_growth_kib) {
    const std::optional<double>& growth = result.monitor.rss_growth_after_warm_up_kib;
    if (!growth) {
      failed.push_back("rss_growth_kib: not measured (the run ended before " +
                       format("%.0f", expect.rss_warm_up_s) + " s, or no /proc)");
    } else if (*growth > *expect.max_rss_growth_kib) {
      failed.push_back("rss_growth_kib after " + format("%.0f", expect.rss_warm_up_s) +
                       " s: expected <= " + format("%.0f", *expect.max_rss_growth_kib) + ", got " +
                       format("%.0f", *growth));
    }
  }
  if (expect.motors_stopped && *expect.motors_stopped != result.motors_stopped) {
    failed.push_back(std::string("motors_stopped: expected ") +
                     (*expect.motors_stopped ? "true" : "false") + ", got " +
                     (result.motors_stopped ? "true" : "false"));
  }
  return failed.empty();
}

std::string report_json(const SessionResult& r) {
  // The controller's keys come from firmware's writer (handctl run's too);
  // the session's are added around them.
  nlohmann::json report = firmware::controller_report_json(r.controller);
  report["rt"]["setup_failures"] = r.rt_setup_failures;
  report["rt"]["measured_rate_hz"] = r.measured_rate_hz;
  const bool lockstep = r.mode == "lockstep";
  report["rt"]["clock"] = lockstep
                              ? "simulated: the PeriodicDriver sleeps on the simulated clock, so "
                                "wake-up latency and overruns are 0 by construction; compute "
                                "times are on the host's clock"
                              : "real: CLOCK_MONOTONIC (PosixClock), PeriodicDriver on its own "
                                "thread, best effort";
  if (!lockstep) {
    report["rt"]["device_step_late_us_p99"] = r.device_step_late_us_p99;
    report["rt"]["device_step_late_us_max"] = r.device_step_late_us_max;
    report["rt"]["device_step_us_p99"] = r.device_step_us_p99;
    report["rt"]["device_step_us_max"] = r.device_step_us_max;
  }
  if (r.has_can) {
    report["can"]["bus_load"] = r.can_bus_load;
  }
  if (r.bus_audit) {
    const MotionAuditFigures& audit = *r.bus_audit;
    report["can"]["analyser"] = {{"host_frames", audit.host_frames},
                                 {"motion_frames", audit.motion_frames},
                                 {"stop_frames", audit.stop_frames},
                                 {"position_setpoints", audit.p_setpoints},
                                 {"setpoints_out_of_range", audit.p_out_of_range},
                                 {"setpoint_steps_over_limit", audit.p_step_over_limit},
                                 {"max_setpoint_step_counts", audit.max_p_step_counts},
                                 {"close_torque_over_limit", audit.mt_over_limit},
                                 {"motion_after_stop", audit.motion_after_stop}};
  }
  {
    const SessionMonitorFigures& monitor = r.monitor;
    nlohmann::json samples = nlohmann::json::array();
    for (std::size_t i = 0; i < monitor.memory.size(); i += 10) {  // every 10 s
      samples.push_back({monitor.memory[i].at_s, monitor.memory[i].rss_kib});
    }
    double max_kib = 0.0;
    for (const MemorySample& sample : monitor.memory) {
      max_kib = std::max(max_kib, sample.rss_kib);
    }
    report["memory"] = {
        {"rss_kib_first", monitor.memory.empty() ? nlohmann::json(nullptr)
                                                 : nlohmann::json(monitor.memory.front().rss_kib)},
        {"rss_kib_max", max_kib},
        {"warm_up_s", monitor.warm_up_s},
        {"rss_growth_after_warm_up_kib", optional_json(monitor.rss_growth_after_warm_up_kib)},
        {"samples_every_10_s", samples}};
    report["planner"]["closings_per_minute"] = monitor.closings_per_minute;
  }
  report["fault"] = {{"injected_at_s", optional_json(r.fault_injected_at_s)},
                     {"reaction_s", optional_json(r.reaction_s)},
                     {"last_motion_before_s", optional_json(r.last_motion_before_fault_s)},
                     {"first_stop_after_s", optional_json(r.first_stop_after_fault_s)}};
  report["controller"]["motors_stopped"] = r.motors_stopped;
  report["grasp_held"] = r.grasp_held;
  report["time_to_first_preshape_s"] = optional_json(r.time_to_first_preshape_s);
  report["time_to_close_s"] = optional_json(r.time_to_close_s);
  report["preshape_target"] = {{"changes", r.target_changes},
                               {"max_changes_per_s", r.max_target_changes_per_s}};
  report["wrist_filter"] = {{"noise_estimate_m", r.wrist_noise_estimate_m},
                            {"noise_estimate_rad", r.wrist_noise_estimate_rad}};
  if (r.posture_at_close) {
    nlohmann::json wished = nlohmann::json::array();
    for (const double amplitude : r.posture_at_close->wished_amplitudes) {
      wished.push_back(std::isnan(amplitude) ? nlohmann::json(nullptr) : nlohmann::json(amplitude));
    }
    report["posture_at_close"] = {{"wished_amplitudes", wished},
                                  {"grasp_amplitudes", r.posture_at_close->grasp_amplitudes}};
  } else {
    report["posture_at_close"] = nullptr;
  }
  report["epsilon"] = optional_json(r.epsilon);
  if (r.lift_test) {
    const LiftOutcome& lift = *r.lift_test;
    report["lift_test"] = {
        {"held", lift.held},
        {"max_displacement_m", lift.max_displacement_m},
        {"max_rotation_rad", lift.max_rotation_rad},
        {"initial_penetration_m", lift.initial_penetration_m},
        {"held_per_direction", lift.held_per_direction},
        {"method",
         "planner/closing LiftTest (ODE; the hand's own drive and torques, mass = mesh volume x "
         "density; 0.1 s squeeze, then gravity along +-x,+-y,+-z for up to 1 s each; held: under "
         "10 mm and 15 deg in every direction) at the executed grasp: true wrist pose at 'close', "
         "emulated joint angles after the close"}};
  } else {
    report["lift_test"] = nullptr;
  }
  report["approaches_tried"] = r.approaches_tried;
  report["time_to_hold_s"] = optional_json(r.time_to_hold_s);
  report["retries"] = r.retries;
  report["slips"] = r.slips;
  report["executed_grasp"] = {
      {"planned_closed_dofs_rad", r.planned_closed_dofs_rad},
      {"executed_dofs_rad", r.executed_dofs_rad},
      {"wrist_position_error_m", r.grasp_position_error_m},
      {"dofs_stopped_on_object", optional_json(r.dofs_stopped_on_object)},
      {"planned_lift_held",
       r.planned_lift_test ? nlohmann::json(r.planned_lift_test->held) : nlohmann::json(nullptr)}};
  report["scenario"] = r.scenario;
  report["mode"] = r.mode;
  report["seed"] = r.seed;
  report["grasps_executed"] = r.grasps_executed;
  report["grasps_held"] = r.grasps_held;
  report["simulated_s"] = r.simulated_s;
  report["wall_s"] = r.wall_s;
  report["expectations_failed"] = r.failed_expectations;
  return report.dump(2) + "\n";
}

std::string summary_text(const SessionResult& r) {
  std::string text;
  char line[256];
  std::snprintf(line, sizeof line, "scenario %s: %s hand, object %s, %s, seed %llu\n",
                r.scenario.c_str(), r.hand.c_str(), r.object.c_str(), r.mode.c_str(),
                static_cast<unsigned long long>(r.seed));
  text += line;
  std::snprintf(line, sizeof line,
                "grasp held: %s   first pre-shape: %s   close pressed: %s   epsilon: %s\n",
                r.grasp_held ? "yes" : "no", seconds_or_never(r.time_to_first_preshape_s).c_str(),
                seconds_or_never(r.time_to_close_s).c_str(),
                r.epsilon ? format("%.4f", *r.epsilon).c_str() : "-");
  text += line;
  if (r.lift_test) {
    std::snprintf(line, sizeof line,
                  "lift test: %s (max displacement %.1f mm, rotation %.1f deg)   approaches "
                  "tried: %u\n",
                  r.lift_test->held ? "held" : "dropped", r.lift_test->max_displacement_m * 1e3,
                  r.lift_test->max_rotation_rad * 180.0 / 3.14159265358979, r.approaches_tried);
  } else {
    std::snprintf(line, sizeof line, "lift test: not run   approaches tried: %u\n",
                  r.approaches_tried);
  }
  text += line;
  std::snprintf(
      line, sizeof line,
      "rt: %llu cycles, %llu overruns, compute p99.9 %.1f us (max %.1f us), "
      "allocations after arming: %s\n",
      static_cast<unsigned long long>(r.cycles), static_cast<unsigned long long>(r.overruns),
      r.compute_us_p999, r.compute_us_max,
      r.allocations_after_arm ? std::to_string(*r.allocations_after_arm).c_str() : "not measured");
  text += line;
  if (r.mode != "lockstep") {
    std::snprintf(line, sizeof line,
                  "rt (real clock): %.1f Hz measured for %.0f Hz, wake-up latency p99 %.1f us "
                  "(max %.1f us), %llu releases missed%s\n",
                  r.measured_rate_hz, r.rate_hz, r.latency_us_p99, r.latency_us_max,
                  static_cast<unsigned long long>(r.missed_releases),
                  r.rt_setup_failures.empty() ? "" : ", best effort (SCHED_FIFO/affinity refused)");
    text += line;
  }
  if (r.has_can) {
    std::snprintf(line, sizeof line, "can: %llu frames sent, %llu received, bus load %.1f %%\n",
                  static_cast<unsigned long long>(r.can_frames_tx),
                  static_cast<unsigned long long>(r.can_frames_rx), 100.0 * r.can_bus_load);
    text += line;
  } else {
    std::snprintf(
        line, sizeof line,
        "motors: simulated (no CAN model), %s DOFs stopped on the "
        "object at the lift\n",
        r.dofs_stopped_on_object ? std::to_string(*r.dofs_stopped_on_object).c_str() : "-");
    text += line;
  }
  if (!r.monitor.memory.empty()) {
    double max_kib = 0.0;
    for (const MemorySample& sample : r.monitor.memory) {
      max_kib = std::max(max_kib, sample.rss_kib);
    }
    std::snprintf(line, sizeof line,
                  "memory: RSS %.1f MiB at start, %.1f MiB max, growth after %.0f s: %s\n",
                  r.monitor.memory.front().rss_kib / 1024.0, max_kib / 1024.0, r.monitor.warm_up_s,
                  r.monitor.rss_growth_after_warm_up_kib
                      ? format("%.0f KiB", *r.monitor.rss_growth_after_warm_up_kib).c_str()
                      : "-");
    text += line;
  }
  if (r.fault_injected_at_s && r.reaction_s) {
    std::snprintf(
        line, sizeof line,
        "fault: injected at %.3f s, last motion command %.1f ms after it%s%s   "
        "motion after the stop: %llu\n",
        *r.fault_injected_at_s, *r.reaction_s * 1e3,
        r.first_stop_after_fault_s ? ", stop at " : ", no stop",
        r.first_stop_after_fault_s ? format("%.3f s", *r.first_stop_after_fault_s).c_str() : "",
        static_cast<unsigned long long>(r.bus_audit ? r.bus_audit->motion_after_stop : 0));
    text += line;
  }
  std::snprintf(line, sizeof line,
                "tracker: %llu records, %llu resyncs, noise estimate %.1f mm %.2f deg   "
                "pre-shape target: %llu changes, at most %u in a second   controller: %s, %s%s%s\n",
                static_cast<unsigned long long>(r.tracker_records),
                static_cast<unsigned long long>(r.tracker_resyncs), r.wrist_noise_estimate_m * 1e3,
                r.wrist_noise_estimate_rad * 180.0 / std::numbers::pi,
                static_cast<unsigned long long>(r.target_changes), r.max_target_changes_per_s,
                r.lifecycle.c_str(), r.interaction.c_str(),
                r.fault_reason.empty() ? "" : ", fault ", r.fault_reason.c_str());
  text += line;
  if (r.posture_channel_enabled) {
    std::string amplitudes;
    if (r.posture_at_close) {
      const PostureAtClose& at = *r.posture_at_close;
      for (std::size_t k = 0; k < at.grasp_amplitudes.size(); ++k) {
        const std::string wished = std::isnan(at.wished_amplitudes[k])
                                       ? std::string("free")
                                       : format("wished %.2f", at.wished_amplitudes[k]);
        std::snprintf(line, sizeof line, " e%zu %s -> %.2f", k, wished.c_str(),
                      at.grasp_amplitudes[k]);
        amplitudes += line;
      }
    }
    const firmware::PostureChannelCounters& c = r.posture_channel;
    std::snprintf(
        line, sizeof line,
        "posture channel: %llu readings, %llu invalid, %llu clamped, %llu stale losses%s%s\n",
        static_cast<unsigned long long>(c.readings),
        static_cast<unsigned long long>(c.invalid_values),
        static_cast<unsigned long long>(c.clamped_values),
        static_cast<unsigned long long>(c.stale_losses),
        amplitudes.empty() ? "" : "   at close:", amplitudes.c_str());
    text += line;
  }
  std::snprintf(line, sizeof line,
                "planner: %llu slices, %llu stage-1 steps, %llu closings, %llu accepted, "
                "%llu hold checks (%llu dropped)   %.1f s simulated in %.1f s\n",
                static_cast<unsigned long long>(r.planner_slices),
                static_cast<unsigned long long>(r.stage1_steps),
                static_cast<unsigned long long>(r.stage2_closings),
                static_cast<unsigned long long>(r.stage2_accepted),
                static_cast<unsigned long long>(r.stage2_hold_checks),
                static_cast<unsigned long long>(r.stage2_not_held), r.simulated_s, r.wall_s);
  text += line;
  if (r.failed_expectations.empty()) {
    text += "expectations: all met\n";
  } else {
    for (const std::string& failure : r.failed_expectations) {
      text += "expectation FAILED: " + failure + "\n";
    }
  }
  return text;
}

}  // namespace sim
