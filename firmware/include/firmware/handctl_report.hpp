// handctl run's HTML session report (--html FILE.html, issue 17): the run as
// the controller saw it, the same page as handsim's. Sampled on the control
// thread (never the RT thread) from the RT loop's telemetry (the hand pose
// from the tracker, the motors' measured DOFs, the position setpoints, the
// states) and the planner's snapshots as the loop read them; the hand at
// its first hold is the executed grasp. What a real run cannot show: the
// CAN bus load (the SocketCAN counters are the RT thread's; the HIL's
// candump log has it) and the breakaway of the fingers' distal joints (the
// motor feedback has none: the replay draws them coupled).
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "firmware/controller_session.hpp"
#include "firmware/periodic_driver.hpp"
#include "firmware/session_recording.hpp"
#include "planner/models/hand_model.hpp"
#include "planner/models/object_model.hpp"
#include "planner/online/solution_snapshot.hpp"

namespace firmware {

class HandctlReport {
 public:
  // Samples allocated now (before arming), for a run of unknown length.
  HandctlReport();

  double period_s() const noexcept { return recording_.period_s(); }
  const SessionRecording& recording() const noexcept { return recording_; }
  // Control thread, while armed: one frame at t_s (seconds since arming);
  // none until the loop has both a tracker pose and motor feedback.
  void sample(double t_s, ControllerSession& session, std::uint64_t stage2_closings) noexcept;
  // After the RT thread stopped: its full-rate histograms.
  void finish(const CycleStats& stats) noexcept;
  // Throws std::runtime_error naming the file when it cannot be written or
  // nothing was recorded. report: handctl's JSON run report, shown as the
  // summary with its headline figures as text.
  void write(const std::string& path, const planner::models::HandModel& hand,
             const planner::models::ObjectModel& object, const std::string& config_path,
             const nlohmann::json& report) const;

 private:
  SessionRecording recording_;
  planner::online::SolutionSnapshot none_seen_{};
};

// The text summary of a handctl run report (a few lines, as the status line).
std::string handctl_summary_text(const nlohmann::json& report);

}  // namespace firmware
