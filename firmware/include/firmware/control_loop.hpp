// One cycle of the RT loop (issue 8): tracker and inputs, the hand pose in
// the object frame (from the wrist's) out to the planner, newest solutions in, interaction state
// machine, safety envelope, motor commands, motor feedback and watchdogs,
// telemetry. run_cycle() is separate from the periodic driver so lockstep
// tests and the simulator call it directly with their own time.
#pragma once

#include <array>
#include <atomic>
#include <cstdint>
#include <optional>

#include "firmware/controller_config.hpp"
#include "firmware/interaction.hpp"
#include "firmware/lifecycle.hpp"
#include "firmware/log_ring.hpp"
#include "firmware/ports/hand_actuator.hpp"
#include "firmware/ports/wrist_tracker.hpp"
#include "firmware/posture_channel.hpp"
#include "firmware/safety_envelope.hpp"
#include "firmware/telemetry.hpp"
#include "firmware/wrist_filter.hpp"
#include "firmware/wrist_frame.hpp"
#include "hal/command_input.hpp"
#include "hal/posture_channel.hpp"
#include "planner/core/latest_value_box.hpp"
#include "planner/online/posture_wish.hpp"
#include "planner/online/solution_snapshot.hpp"

namespace firmware {

using HandPoseBox = planner::LatestValueBox<planner::online::HandPoseInput>;
using SnapshotBox = planner::LatestValueBox<planner::online::SolutionSnapshot>;
using TelemetryBox = planner::LatestValueBox<ControlTelemetry>;

struct ControlLoopPorts {
  HandActuator& actuator;
  WristTracker& tracker;
  hal::CommandInput& commands;
  HandPoseBox& hand_to_planner;         // RT loop writes
  SnapshotBox& snapshots_from_planner;  // RT loop reads
  TelemetryBox& telemetry;              // RT loop writes
  Lifecycle& lifecycle;
  LogRing& log;
  // Optional (nullptr: none): the RT loop copies each new snapshot it reads
  // here, for one observer off the RT path (handctl's session report); a
  // copy of a few kB when the planner publishes, wait-free.
  SnapshotBox* snapshots_to_observer;
  // Optional (nullptr: none): the user's posture channels (posture_channel.*
  // in the configuration turns them on).
  hal::PostureChannelInput* posture_channel;
};

class ControlLoop {
 public:
  // Configuration time: copies what it needs into fixed-size members.
  // `eigengrasps`: the hand model's (PlannerService::eigengrasp_basis), for
  // the posture channels; empty: the channels wish nothing.
  ControlLoop(const ControllerConfig& config, const ControlLoopPorts& ports,
              const planner::online::EigengraspBasis& eigengrasps = {}) noexcept;

  // One cycle at time now_ns (the loop's own clock). Motors are commanded
  // only while the lifecycle is armed; entering fault stops them once.
  // \note real-time safe
  void run_cycle(hal::TimeNs now_ns) noexcept;

  // The periodic driver's measurements, carried into the telemetry.
  // \note real-time safe
  void set_cycle_measurements(std::uint64_t overruns, std::int64_t last_compute_ns,
                              std::int64_t max_compute_ns) noexcept;

  // Set by the "shutdown" user command. Any thread.
  bool shutdown_requested() const noexcept {
    return shutdown_requested_.load(std::memory_order_acquire);
  }

  // RT thread (or after it stopped): the telemetry of the latest cycle.
  const ControlTelemetry& telemetry() const noexcept { return telemetry_; }
  InteractionState interaction_state() const noexcept { return interaction_.state(); }
  std::span<const double> setpoint() const noexcept { return envelope_.setpoint(); }

 private:
  void poll_posture_channel(hal::TimeNs now_ns) noexcept;
  void poll_tracker(hal::TimeNs now_ns) noexcept;
  void poll_commands(hal::TimeNs now_ns) noexcept;
  void read_snapshot(hal::TimeNs now_ns) noexcept;
  void command_hand(hal::TimeNs now_ns) noexcept;
  void read_feedback_and_watch(hal::TimeNs now_ns) noexcept;
  // False (and the fault raised, motors stopped) when the actuator is lost.
  bool watch_actuator_health(hal::TimeNs now_ns) noexcept;
  void enter_safe_state_once() noexcept;
  void count_failure(hal::TimeNs now_ns, hal::Status status) noexcept;
  // Recovery (RecoveryConfig): an "open" press in fault, and the attempt.
  void note_open_press_in_fault(hal::TimeNs now_ns) noexcept;
  void try_recover(hal::TimeNs now_ns) noexcept;

  ControlLoopPorts ports_;
  WristFrame wrist_frame_;
  WristFilter wrist_filter_;
  double wrist_sigma_m_ = 0.0;  // the newest estimate's uncertainty
  double wrist_sigma_rad_ = 0.0;
  bool posture_enabled_;
  PostureChannelProcessor posture_;
  SafetyEnvelope envelope_;
  InteractionStateMachine interaction_;
  hal::TimeNs tracker_silent_ns_;
  hal::TimeNs planner_stall_ns_;
  RecoveryConfig recovery_;
  hal::TimeNs recovery_window_ns_;

  // State carried between cycles (RT thread only).
  hal::WristSample sample_{};
  std::optional<planner::Pose> X_ObjectHand_;  // from the newest valid sample
  hal::TimeNs last_sample_ns_ = 0;
  bool have_sample_ = false;
  bool tracker_ok_ = false;
  const planner::online::SolutionSnapshot* snapshot_ = nullptr;
  std::uint64_t observed_sequence_ = 0;  // the last snapshot copied to the observer
  bool close_requested_ = false;
  bool open_requested_ = false;
  hal::TimeNs close_event_ns_ = 0;
  HandFeedback feedback_{};
  bool have_feedback_ = false;
  bool envelope_synced_ = false;  // setpoint follows the commanded posture
  bool safe_state_entered_ = false;
  std::array<hal::TimeNs, RecoveryConfig::kMaxOpenPresses> open_presses_ns_{};
  std::uint32_t open_presses_ = 0;  // in open_presses_ns_, oldest first
  bool recovery_requested_ = false;
  ControlTelemetry telemetry_{};
  std::atomic<bool> shutdown_requested_{false};
};

}  // namespace firmware
