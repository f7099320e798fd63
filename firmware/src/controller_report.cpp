// The one writer of the controller report's keys; see the header.
#include "firmware/controller_report.hpp"

namespace firmware {

namespace {

nlohmann::json summary_json(const DurationSummary& summary) {
  return {{"count", summary.count}, {"min", summary.min_ns},    {"mean", summary.mean_ns},
          {"p99", summary.p99_ns},  {"p99_9", summary.p999_ns}, {"max", summary.max_ns}};
}

template <typename T>
nlohmann::json optional_json(const std::optional<T>& value) {
  return value ? nlohmann::json(*value) : nlohmann::json(nullptr);
}

}  // namespace

nlohmann::json controller_report_json(const ControllerReport& r) {
  nlohmann::json report;
  report["rt"] = {{"rate_hz", r.rate_hz},
                  {"cycles", r.cycles},
                  {"overruns", r.overruns},
                  {"missed_releases", r.missed_releases},
                  {"compute_over_period", r.compute_over_period},
                  {"wake_latency_ns", summary_json(r.wake_latency)},
                  {"compute_ns", summary_json(r.compute)},
                  {"setup_failures", r.setup_failures},
                  {"setup_notes", r.setup_notes}};
  report["allocations_after_arm"] = optional_json(r.allocations_after_arm);
  report["controller"] = {{"lifecycle", r.lifecycle},
                          {"ended_in_fault", r.lifecycle == "fault"},
                          {"fault_reason", r.fault_reason.empty() ? nlohmann::json(nullptr)
                                                                  : nlohmann::json(r.fault_reason)},
                          {"interaction", r.interaction},
                          {"close_commands", r.close_commands},
                          {"close_refused", r.close_refused},
                          {"last_close_latency_ns", r.last_close_latency_ns},
                          {"rejected_targets", r.rejected_targets},
                          {"rejected_solutions", r.rejected_solutions},
                          {"recoveries", r.recoveries},
                          {"recoveries_refused", r.recoveries_refused}};
  const planner::online::PlannerCountersSnapshot& p = r.planner.pipeline;
  report["planner"] = {
      {"hand", r.hand},
      {"object", r.object},
      {"mode", std::string(r.planner_lockstep ? "lockstep" : "threads")},
      {"tester_threads", r.tester_threads},
      {"slices", p.slices},
      {"stage1_evals", r.planner.stage1_evaluations},
      {"stage1_steps", p.stage1_steps},
      {"retargets", p.retargets},
      {"candidates_queued", p.candidates_queued},
      {"candidates_dropped", p.candidates_dropped},
      {"stage2_closings", p.stage2_closings},
      {"stage2_capped", p.stage2_capped},
      {"stage2_accepted", p.stage2_accepted},
      {"stage2_hold_checks", p.stage2_hold_checks},
      {"stage2_not_held", p.stage2_not_held},
      {"idle_search_steps", p.idle_search_steps},
      {"idle_search_closings", p.idle_search_closings},
      {"snapshots_published", p.snapshots_published},
      {"time_to_first_solution_s",
       p.first_solution_ns >= 0
           ? nlohmann::json(1e-9 * static_cast<double>(p.first_solution_ns - p.started_ns))
           : nlohmann::json(nullptr)},
      {"solutions_seen_by_loop", r.solutions_seen_by_loop},
      {"stalled_at_end", r.planner_stalled_at_end}};
  if (r.has_can) {
    report["can"] = {{"frames_tx", r.can.frames_tx},
                     {"frames_rx", r.can.frames_rx},
                     {"tx_dropped", r.can.tx_dropped},
                     {"rx_overflows", r.can.rx_overflows},
                     {"error_frames", r.can.error_frames},
                     {"bus_off_events", r.can.bus_off_events},
                     {"error_passive_events", r.can.error_passive_events},
                     {"hand_replies", r.hand_link.position_replies},
                     {"hand_unexpected_frames", r.hand_link.unexpected_frames},
                     {"hand_send_failures", r.hand_link.send_failures},
                     {"hand_reply_timeouts", r.hand_link.reply_timeouts}};
  } else {
    report["can"] = nullptr;
  }
  report["tracker"] = {{"samples", r.tracker_samples},
                       {"resyncs", r.tracker_resyncs},
                       {"rejected_bytes", r.tracker_rejected_bytes},
                       {"out_of_range", r.tracker_out_of_range}};
  if (r.posture_channel_enabled) {
    const PostureChannelCounters& c = r.posture_channel;
    report["posture_channel"] = {{"readings", c.readings},
                                 {"invalid_values", c.invalid_values},
                                 {"clamped_values", c.clamped_values},
                                 {"stale_losses", c.stale_losses},
                                 {"device_errors", c.device_errors}};
  } else {
    report["posture_channel"] = nullptr;
  }
  report["log"] = {{"records_dropped", r.log_records_dropped}};
  return report;
}

}  // namespace firmware
