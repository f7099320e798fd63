// handctl run's HTML session report; see the header.
#include "firmware/handctl_report.hpp"

#include <algorithm>
#include <cstdio>
#include <stdexcept>

#include "firmware/recording_report.hpp"
#include "planner/core/pose.hpp"
#include "planner/report/report_data.hpp"

namespace firmware {

namespace {

HandPosture posture_of(std::uint32_t dof_count, const std::array<double, kMaxHandDofs>& rad) {
  HandPosture posture;
  posture.dof_count = std::min<std::size_t>(dof_count, kMaxHandDofs);
  std::copy_n(rad.begin(), posture.dof_count, posture.dofs_rad.begin());
  return posture;  // breakaway not known from the motors: left engaged, the default
}

std::string number_text(const nlohmann::json& value, const char* format, double scale = 1.0) {
  if (!value.is_number()) {
    return "-";
  }
  char text[64];
  std::snprintf(text, sizeof text, format, value.get<double>() * scale);
  return text;
}

}  // namespace

// As a run of unknown length (20 ms, thinned when full): handctl's
// --duration-s is often only an upper bound, not the run's length.
HandctlReport::HandctlReport() : recording_(0.0) {}

void HandctlReport::sample(double t_s, ControllerSession& session,
                           std::uint64_t stage2_closings) noexcept {
  const ControlTelemetry* telemetry = session.telemetry_box().read();
  const planner::online::SolutionSnapshot* seen = session.observed_snapshots().read();
  if (telemetry == nullptr || !telemetry->has_hand_pose || telemetry->dof_count == 0) {
    return;
  }
  const planner::Pose X_ObjectHand = planner::from_row_major(telemetry->X_ObjectHand);
  const HandPosture measured = posture_of(telemetry->dof_count, telemetry->measured_rad);
  recording_.sample(t_s, X_ObjectHand, measured,
                    posture_of(telemetry->dof_count, telemetry->setpoint_rad), *telemetry,
                    telemetry->lifecycle, seen != nullptr ? *seen : none_seen_, stage2_closings, 0);
  if (telemetry->interaction == InteractionState::holding &&
      telemetry->lifecycle == LifecycleState::armed) {
    recording_.note_executed(X_ObjectHand, measured);  // the first hold only
  }
}

void HandctlReport::finish(const CycleStats& stats) noexcept {
  recording_.set_cycle_histograms(stats.wake_latency, stats.compute);
}

std::string handctl_summary_text(const nlohmann::json& report) {
  const nlohmann::json& rt = report.at("rt");
  const nlohmann::json& controller = report.at("controller");
  const nlohmann::json& planner = report.at("planner");
  std::string text = "handctl run: " + report.value("config", std::string("-")) + ", hand " +
                     planner.value("hand", std::string("-")) + ", object " +
                     planner.value("object", std::string("-")) + ", " +
                     number_text(report.value("duration_s", nlohmann::json()), "%.1f") +
                     " s armed\n";
  text += "controller: " + controller.value("lifecycle", std::string("-")) + ", " +
          controller.value("interaction", std::string("-"));
  if (controller.value("ended_in_fault", false)) {
    text += ", fault " + controller.value("fault_reason", std::string("-"));
  }
  text += "   close commands: " + controller.at("close_commands").dump() + "\n";
  text += "rt: " + rt.at("cycles").dump() + " cycles at " + number_text(rt.at("rate_hz"), "%.0f") +
          " Hz, " + rt.at("overruns").dump() + " overruns, wake-up latency p99 " +
          number_text(rt.at("wake_latency_ns").at("p99"), "%.1f", 1e-3) + " us, compute p99.9 " +
          number_text(rt.at("compute_ns").at("p99_9"), "%.1f", 1e-3) + " us\n";
  text += "planner: " + planner.at("stage1_evals").dump() + " stage-1 evals, " +
          planner.at("stage2_closings").dump() + " closings, " +
          planner.at("stage2_accepted").dump() + " accepted\n";
  return text;
}

void HandctlReport::write(const std::string& path, const planner::models::HandModel& hand,
                          const planner::models::ObjectModel& object,
                          const std::string& config_path, const nlohmann::json& report) const {
  nlohmann::json data;
  try {
    data = recording_report_json(recording_, hand, object, false);
  } catch (const std::runtime_error& error) {
    throw std::runtime_error(path + ": " + error.what());  // write_page's errors name it too
  }
  data["kind"] = "session";
  data["session"] = {
      {"program", "handctl"},
      {"scenario", config_path},
      {"hand", report.at("planner").value("hand", std::string())},
      {"object", report.at("planner").value("object", std::string())},
      {"mode", report.value("best_effort", false) ? "hardware, best effort" : "hardware"}};
  data["summary"] = {{"text", handctl_summary_text(report)}, {"report", report}};
  planner::report::write_page(path, data);
}

}  // namespace firmware
