// The controller's part of a run report, one schema for handctl run, handsim
// run and the HIL: RT loop figures, allocations after arming, controller
// state, planner counters, CAN and tracker counters. ControllerAssembly
// fills it; controller_report_json() is the one writer of its keys
// (README "Run report"). Configuration/report time only.
#pragma once

#include <cstdint>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "drivers/barrett/hand_link.hpp"
#include "firmware/controller_planner.hpp"
#include "firmware/duration_histogram.hpp"
#include "firmware/posture_channel.hpp"
#include "hal/can_bus.hpp"

namespace firmware {

struct ControllerReport {
  // rt
  double rate_hz = 0.0;
  std::uint64_t cycles = 0;
  std::uint64_t overruns = 0;
  std::uint64_t missed_releases = 0;
  std::uint64_t compute_over_period = 0;
  DurationSummary wake_latency;
  DurationSummary compute;
  std::int64_t compute_p999_ns = 0;
  std::int64_t wake_latency_p99_ns = 0;
  std::optional<std::uint64_t> allocations_after_arm;  // nullopt: not counted
  std::vector<std::string> setup_failures;
  std::vector<std::string> setup_notes;

  // controller
  std::string lifecycle;
  std::string fault_reason;  // empty unless lifecycle is fault
  std::string interaction;
  std::uint64_t close_commands = 0;
  std::uint64_t close_refused = 0;
  std::int64_t last_close_latency_ns = -1;
  std::uint64_t rejected_targets = 0;
  std::uint64_t rejected_solutions = 0;
  std::uint64_t recoveries = 0;
  std::uint64_t recoveries_refused = 0;

  // planner
  std::string hand;
  std::string object;
  std::size_t tester_threads = 0;
  bool planner_lockstep = false;
  PlannerCounters planner;
  std::uint32_t solutions_seen_by_loop = 0;
  bool planner_stalled_at_end = false;

  // can (Barrett hands only)
  bool has_can = false;
  hal::CanCounters can{};
  drivers::barrett::HandLinkCounters hand_link{};

  // tracker
  std::uint64_t tracker_samples = 0;
  std::uint64_t tracker_resyncs = 0;
  std::uint64_t tracker_rejected_bytes = 0;
  std::uint64_t tracker_out_of_range = 0;

  // posture channels (posture_channel.enabled)
  bool posture_channel_enabled = false;
  PostureChannelCounters posture_channel{};

  std::uint64_t log_records_dropped = 0;
};

// {"rt": ..., "allocations_after_arm": ..., "controller": ..., "planner": ...,
//  "can": ... or null, "tracker": ..., "log": ...}; callers add their own keys.
nlohmann::json controller_report_json(const ControllerReport& report);

}  // namespace firmware
