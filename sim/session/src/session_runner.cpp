// The one runner of a handsim session, lockstep or realtime: the controller
// assembly (the same as handctl's) over the simulated devices, the scripted
// user, and the loop of session_time.hpp; see session_runner.hpp.
#include "sim/session_runner.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "firmware/controller_assembly.hpp"
#include "firmware/session_recording.hpp"
#include "html_report.hpp"
#include "planner/closing/lift_test.hpp"
#include "planner/models/ode_thread.hpp"
#include "planner/report/report_data.hpp"
#include "session_config.hpp"
#include "session_devices.hpp"
#include "session_parts.hpp"
#include "session_time.hpp"
#include "sim/replay_writer.hpp"
#include "sim/scripted_user.hpp"
#include "sim/session_report.hpp"
#include "sim/simulated_hand_rig.hpp"

namespace sim {

namespace {

using detail::kArmTimeNs;
using detail::kNsPerS;
using detail::to_ns;
using detail::to_s;

constexpr hal::TimeNs kReplayPeriodNs = 20'000'000;

// A lift the user finished: tested after the run, so the world thread never
// stops stepping the devices for the ODE lift test.
struct PendingLift {
  planner::Pose grasp_X_ObjectHand;
  HandPosture posture;
  bool controller_holding = false;
  std::optional<std::uint32_t> dofs_stopped_on_object;
};

// The world thread's side of a session between two RT cycles.
class SessionWorld {
 public:
  SessionWorld(const SessionOptions& options, firmware::ControllerAssembly& assembly,
               detail::SessionDevices& devices, SessionResult& result)
      : options_(options),
        scenario_(options.scenario),
        assembly_(assembly),
        planner_(assembly.planner()),
        rig_(devices.rig()),
        user_(devices.user()),
        commands_(devices.commands()),
        result_(result),
        replay_(options.replay_path),
        slice_ns_(to_ns(assembly.config().planner.slice_s)),
        monitor_(scenario_.duration_s, scenario_.expect.rss_warm_up_s) {
    lifts_.reserve(std::max(scenario_.user.cycles, scenario_.user.human.max_attempts) + 1);
    if (!options.html_path.empty()) {
      recording_.emplace(scenario_.duration_s);
    }
  }

  // After the loop's cycle at now_ns: the user sees what the controller
  // shows and reacts; the planner does its lockstep work.
  void after_cycle(hal::TimeNs now_ns);
  // Before the loop's next cycle: the wrist as the user holds it, then (after
  // the devices stepped) the scenario's faults and the planner's newest
  // snapshot relayed to the loop.
  void before_devices_step() noexcept { rig_.set_hand_pose(user_.X_ObjectHand()); }
  void after_devices_step(hal::TimeNs now_ns) noexcept;
  bool user_done() const noexcept { return user_.phase() == UserPhase::done; }
  const SessionMonitorFigures& monitor() const noexcept { return monitor_.figures(); }
  // The HTML report's samples (nullopt: no report asked for).
  std::optional<firmware::SessionRecording>& recording() noexcept { return recording_; }

  // After the loop stopped: the lift tests of the grasps the user lifted.
  void run_lift_tests(const planner::models::HandModel& hand,
                      const planner::models::ObjectModel& object);

 private:
  void progress(hal::TimeNs now_ns, const HandPosture& hand_now);
  void inject_faults_and_gestures(hal::TimeNs now_ns) noexcept;
  void inject_can_faults(hal::TimeNs now_ns) noexcept;
  void note_tracker_faults(hal::TimeNs now_ns) noexcept;
  // The first fault's time goes to the report and the bus analyser.
  void note_fault(hal::TimeNs now_ns) noexcept;
  void relay_planner_output(hal::TimeNs now_ns) noexcept;
  void watch_for_jumps(const HandPosture& hand_now) noexcept;
  void note_target_change(hal::TimeNs now_ns) noexcept;
  // The minimum_jerk user with retry_on_slip sees at once whether the object
  // came along: the lift test now, on this thread (in realtime the devices
  // wait for it), its verdict to the user.
  void judge_lift_now(hal::TimeNs now_ns, const PendingLift& lift);

  const SessionOptions& options_;
  const Scenario& scenario_;
  firmware::ControllerAssembly& assembly_;
  firmware::ControllerPlanner& planner_;
  SimulatedHandRig& rig_;
  ScriptedUser& user_;
  ScriptedCommandInput& commands_;
  SessionResult& result_;
  ReplayWriter replay_;
  std::optional<firmware::SessionRecording> recording_;
  hal::TimeNs slice_ns_;
  SessionMonitor monitor_;
  hal::TimeNs next_slice_ns_ = kArmTimeNs;
  hal::TimeNs results_visible_ns_ = kArmTimeNs;
  hal::TimeNs next_progress_ns_ = kArmTimeNs + kNsPerS;
  hal::TimeNs next_replay_ns_ = kArmTimeNs + kReplayPeriodNs;
  hal::TimeNs next_record_ns_ = kArmTimeNs + kReplayPeriodNs;
  firmware::ControlTelemetry telemetry_{};
  planner::online::SolutionSnapshot snapshot_seen_{};  // the relay's copy, the user's "screen"
  planner::online::GraspSolution executed_{};          // the grasp the user closed on first
  std::vector<PendingLift> lifts_;
  std::optional<planner::closing::LiftTest> lift_test_now_;  // judge_lift_now's, built on first use
  bool puck_silenced_ = false;
  bool bus_off_injected_ = false;
  bool puck_back_ = false;
  bool bus_recovered_ = false;
  bool puck_late_ = false;
  bool error_passive_injected_ = false;
  bool send_stall_injected_ = false;
  std::uint32_t error_burst_sent_ = 0;
  std::uint32_t foreign_frames_sent_ = 0;
  bool fault_noted_ = false;
  planner::online::SolutionSnapshot corrupted_{};
  std::size_t gestures_made_ = 0;
  std::optional<HandPosture> previous_posture_;  // after the first recovery
  std::array<firmware::LogRecord, 64> drained_{};
  planner::Pose believed_X_ObjectHand_ = planner::Pose::Identity();  // UserView's
  // Pre-shape target changes (SessionResult::target_changes).
  std::optional<std::uint64_t> last_target_id_;
  std::int64_t change_second_ = -1;
  std::uint32_t changes_in_second_ = 0;
};

void SessionWorld::after_cycle(hal::TimeNs now_ns) {
  if (const firmware::ControlTelemetry* fresh = assembly_.session().telemetry_box().read();
      fresh != nullptr) {
    telemetry_ = *fresh;
  }
  if (!result_.time_to_first_preshape_s &&
      telemetry_.interaction == firmware::InteractionState::preshape) {
    result_.time_to_first_preshape_s = to_s(now_ns - kArmTimeNs);
  }
  note_target_change(now_ns);
  UserView view;
  view.state = telemetry_.interaction;
  view.selected = telemetry_.has_selection
                      ? detail::find_solution(snapshot_seen_, telemetry_.selected_solution_id)
                      : nullptr;
  const HandPosture hand_now = rig_.posture();
  watch_for_jumps(hand_now);
  view.hand_dofs_rad = hand_now.dofs();
  believed_X_ObjectHand_ = planner::from_row_major(telemetry_.X_ObjectHand);
  view.believed_X_ObjectHand = telemetry_.has_hand_pose ? &believed_X_ObjectHand_ : nullptr;
  const UserEvents events = user_.update(now_ns, view);
  if (events.close_pressed) {
    detail::record_close(result_, now_ns, user_, executed_);
    detail::record_posture_at_close(result_, telemetry_, executed_);
  }
  if (events.lift_done && lifts_.size() < lifts_.capacity()) {
    const bool holding = telemetry_.interaction == firmware::InteractionState::holding &&
                         assembly_.lifecycle().state() == firmware::LifecycleState::armed;
    lifts_.push_back(
        {user_.grasp_X_ObjectHand(), hand_now, holding, rig_.dofs_stopped_on_object()});
    if (recording_) {
      recording_->note_executed(user_.grasp_X_ObjectHand(), hand_now);
    }
    if (user_.awaits_lift_verdict()) {
      judge_lift_now(now_ns, lifts_.back());
    }
  }
  // Lockstep: the planner's fixed work for this slice of simulated time.
  if (planner_.lockstep() && now_ns >= next_slice_ns_) {
    planner_.run_deterministic_slice();
    results_visible_ns_ = now_ns + slice_ns_;
    next_slice_ns_ += slice_ns_;
  }
  if (const double armed_s = to_s(now_ns - kArmTimeNs); monitor_.due(armed_s)) {
    monitor_.tick(armed_s, planner_.counters().pipeline.stage2_closings);
  }
  assembly_.log().drain(drained_);
  if (replay_.is_open() && now_ns >= next_replay_ns_) {
    next_replay_ns_ += kReplayPeriodNs;
    replay_.write(to_s(now_ns - kArmTimeNs), user_.X_ObjectHand(), hand_now.dofs(), telemetry_,
                  assembly_.lifecycle().state(), view.selected);
  }
  if (recording_ && now_ns >= next_record_ns_) {
    recording_->sample(to_s(now_ns - kArmTimeNs), user_.X_ObjectHand(), hand_now, rig_.setpoints(),
                       telemetry_, assembly_.lifecycle().state(), snapshot_seen_,
                       planner_.counters().pipeline.stage2_closings, rig_.can_bits());
    // After sample(): a full recording thins itself and doubles its period.
    next_record_ns_ += to_ns(recording_->period_s());
  }
  if (options_.progress && now_ns >= next_progress_ns_) {
    next_progress_ns_ += kNsPerS;
    progress(now_ns, hand_now);
  }
}

void SessionWorld::judge_lift_now(hal::TimeNs now_ns, const PendingLift& lift) {
  if (!lift_test_now_) {
    lift_test_now_.emplace(planner_.hand(), planner_.object(), planner::closing::LiftTestConfig{});
  }
  const bool held =
      lift.controller_holding &&
      lift_test_now_->run(lift.grasp_X_ObjectHand, lift.posture.dofs(), lift.posture.breakaway())
          .held;
  if (held && !result_.time_to_hold_s) {
    result_.time_to_hold_s = to_s(user_.holding_since_ns() - user_.reach_started_ns());
  }
  user_.lift_tested(held, now_ns);
}

void SessionWorld::note_target_change(hal::TimeNs now_ns) noexcept {
  result_.wrist_noise_estimate_m = telemetry_.wrist_noise_m;
  result_.wrist_noise_estimate_rad = telemetry_.wrist_noise_rad;
  if (telemetry_.interaction != firmware::InteractionState::preshape || !telemetry_.has_selection) {
    return;
  }
  if (last_target_id_ && *last_target_id_ != telemetry_.selected_solution_id) {
    ++result_.target_changes;
    const auto second = static_cast<std::int64_t>((now_ns - kArmTimeNs) / kNsPerS);
    changes_in_second_ = second == change_second_ ? changes_in_second_ + 1 : 1;
    change_second_ = second;
    result_.max_target_changes_per_s =
        std::max(result_.max_target_changes_per_s, changes_in_second_);
  }
  last_target_id_ = telemetry_.selected_solution_id;
}

void SessionWorld::progress(hal::TimeNs now_ns, const HandPosture& hand_now) {
  // How far the fingers are from the pre-shape the user is going for.
  double preshape_error_rad = 0.0;
  if (const planner::online::GraspSolution* shown = user_.shown_grasp()) {
    for (std::uint32_t dof = 0; dof < shown->dof_count && dof < hand_now.dof_count; ++dof) {
      preshape_error_rad = std::max(
          preshape_error_rad, std::abs(hand_now.dofs_rad[dof] - shown->pregrasp_dofs_rad[dof]));
    }
  }
  char line[240];
  std::snprintf(
      line, sizeof line,
      "t=%5.1f s  hand %-9s solutions %2u  to grasp %.3f m  pre-shape error %.3f rad  user %s",
      to_s(now_ns - kArmTimeNs), std::string(firmware::to_string(telemetry_.interaction)).c_str(),
      telemetry_.solution_count, telemetry_.selected_translation_m, preshape_error_rad,
      to_string(user_.phase()));
  options_.progress(line);
}

void SessionWorld::watch_for_jumps(const HandPosture& hand_now) noexcept {
  if (telemetry_.recoveries == 0) {
    return;
  }
  if (previous_posture_) {
    double step_rad = result_.max_dof_step_after_recovery_rad.value_or(0.0);
    for (std::size_t dof = 0; dof < hand_now.dof_count; ++dof) {
      step_rad =
          std::max(step_rad, std::abs(hand_now.dofs_rad[dof] - previous_posture_->dofs_rad[dof]));
    }
    result_.max_dof_step_after_recovery_rad = step_rad;
  }
  previous_posture_ = hand_now;
}

namespace {

bool due(const std::optional<double>& at_s, bool done, hal::TimeNs now_ns) noexcept {
  return at_s && !done && now_ns >= kArmTimeNs + to_ns(*at_s);
}

// The planner's output as a broken planner service would pass it on.
void corrupt(planner::online::SolutionSnapshot& snapshot, PlannerCorruption with) noexcept {
  constexpr double kHuge = 1e300;
  const std::size_t count =
      std::min<std::size_t>(snapshot.solution_count, planner::online::kMaxSolutions);
  for (std::size_t index = 0; index < count; ++index) {
    planner::online::GraspSolution& solution = snapshot.solutions[index];
    const std::size_t dofs =
        std::min<std::size_t>(solution.dof_count, planner::online::kMaxSolutionDofs);
    for (std::size_t dof = 0; dof < dofs; ++dof) {
      const double sign = dof % 2 == 0 ? 1.0 : -1.0;
      double value = 0.0;
      switch (with) {
        case PlannerCorruption::nan:
          value = std::numeric_limits<double>::quiet_NaN();
          break;
        case PlannerCorruption::inf:
          value = sign * std::numeric_limits<double>::infinity();
          break;
        case PlannerCorruption::huge:
          value = sign * kHuge;
          break;
        case PlannerCorruption::out_of_range:
          // Just past a joint limit: the Barrett's are 0 and 2.4435 / 3.1416.
          value = dof % 2 == 0 ? -0.05 : solution.pregrasp_dofs_rad[dof] + 3.2;
          break;
      }
      solution.pregrasp_dofs_rad[dof] = value;
      solution.closed_dofs_rad[dof] = value;
    }
    if (with == PlannerCorruption::nan || with == PlannerCorruption::inf) {
      solution.X_ObjectHand[3] = with == PlannerCorruption::nan
                                     ? std::numeric_limits<double>::quiet_NaN()
                                     : std::numeric_limits<double>::infinity();
    }
  }
}

}  // namespace

void SessionWorld::note_fault(hal::TimeNs now_ns) noexcept {
  if (fault_noted_) {
    return;
  }
  fault_noted_ = true;
  result_.fault_injected_at_s = to_s(now_ns - kArmTimeNs);
  rig_.mark_fault(now_ns);
}

void SessionWorld::note_tracker_faults(hal::TimeNs now_ns) noexcept {
  const TrackerFaults& tracker = scenario_.tracker;
  for (const auto* windows : {&tracker.silences_s, &tracker.garbage_s, &tracker.wrong_baud_s}) {
    for (const auto& window : *windows) {
      if (now_ns >= kArmTimeNs + to_ns(window[0])) {
        note_fault(now_ns);
      }
    }
  }
}

void SessionWorld::inject_can_faults(hal::TimeNs now_ns) noexcept {
  const CanFaults& can = scenario_.can;
  if (due(can.puck_silent_at_s, puck_silenced_, now_ns)) {
    puck_silenced_ = rig_.silence_puck(can.silent_puck);
    note_fault(now_ns);
  }
  if (due(can.bus_off_at_s, bus_off_injected_, now_ns)) {
    bus_off_injected_ = rig_.inject_bus_off();
    note_fault(now_ns);
  }
  if (due(can.puck_back_at_s, puck_back_, now_ns)) {
    puck_back_ = rig_.unsilence_puck();
  }
  if (due(can.bus_recovered_at_s, bus_recovered_, now_ns)) {
    bus_recovered_ = rig_.end_bus_off();
  }
  if (due(can.puck_late_at_s, puck_late_, now_ns)) {
    puck_late_ = rig_.set_puck_reply_delay(can.late_puck, to_ns(can.late_reply_s));
    note_fault(now_ns);
  }
  if (due(can.error_passive_at_s, error_passive_injected_, now_ns)) {
    error_passive_injected_ = rig_.inject_bus_state(hal::CanBusState::error_passive);
    note_fault(now_ns);
  }
  if (due(can.send_stall_at_s, send_stall_injected_, now_ns)) {
    send_stall_injected_ = rig_.stall_host_sends(can.send_stall_cycles, to_ns(can.send_stall_s));
    note_fault(now_ns);
  }
  // Bursts: one transition or frame per millisecond from the start time.
  constexpr hal::TimeNs kBurstGapNs = 1'000'000;
  if (can.error_burst_at_s) {
    const hal::TimeNs start_ns = kArmTimeNs + to_ns(*can.error_burst_at_s);
    while (error_burst_sent_ < can.error_burst_count &&
           now_ns >= start_ns + error_burst_sent_ * kBurstGapNs) {
      const bool last = error_burst_sent_ + 1 == can.error_burst_count;
      (void)rig_.inject_bus_state(error_burst_sent_ % 2 == 0 && !last
                                      ? hal::CanBusState::error_warning
                                      : hal::CanBusState::error_active);
      ++error_burst_sent_;
      note_fault(now_ns);
    }
  }
  if (can.foreign_frames_at_s) {
    const hal::TimeNs start_ns = kArmTimeNs + to_ns(*can.foreign_frames_at_s);
    while (foreign_frames_sent_ < can.foreign_frame_count &&
           now_ns >= start_ns + foreign_frames_sent_ * kBurstGapNs) {
      (void)rig_.send_foreign_frame(foreign_frames_sent_);
      ++foreign_frames_sent_;
      note_fault(now_ns);
    }
  }
}

void SessionWorld::inject_faults_and_gestures(hal::TimeNs now_ns) noexcept {
  inject_can_faults(now_ns);
  note_tracker_faults(now_ns);
  const PlannerWork& planner = scenario_.planner;
  if (due(planner.corrupt_at_s, false, now_ns) || due(planner.stall_at_s, false, now_ns)) {
    note_fault(now_ns);
  }
  // The recovery gesture: the configured number of "open" presses, spread
  // over half the configured window.
  const std::vector<double>& gestures = scenario_.user.recovery_gestures_at_s;
  if (gestures_made_ < gestures.size() && now_ns >= kArmTimeNs + to_ns(gestures[gestures_made_])) {
    const firmware::RecoveryConfig& recovery = assembly_.config().recovery;
    const hal::TimeNs gap_ns = to_ns(recovery.within_s / (2.0 * recovery.open_presses));
    for (std::uint32_t press = 0; press < recovery.open_presses; ++press) {
      (void)commands_.schedule(hal::UserCommand::open, now_ns + press * gap_ns);
    }
    ++gestures_made_;
  }
}

void SessionWorld::after_devices_step(hal::TimeNs now_ns) noexcept {
  inject_faults_and_gestures(now_ns);
  // Lockstep: a slice's results become visible one slice after it started,
  // as if the planner needed the slice's time for the work.
  if (!planner_.lockstep() || now_ns >= results_visible_ns_) {
    relay_planner_output(now_ns);
  }
}

void SessionWorld::relay_planner_output(hal::TimeNs now_ns) noexcept {
  const PlannerWork& planner = scenario_.planner;
  if (due(planner.stall_at_s, false, now_ns)) {
    return;  // the loop's heartbeat stops where it was
  }
  if (!due(planner.corrupt_at_s, false, now_ns)) {
    (void)planner_.relay_newest(snapshot_seen_);
    return;
  }
  if (planner_.take_newest(corrupted_)) {
    corrupt(corrupted_, planner.corrupt_with);
    snapshot_seen_ = corrupted_;  // the user sees what the loop selects from
    planner_.relay_to_loop(corrupted_);
  }
}

void SessionWorld::run_lift_tests(const planner::models::HandModel& hand,
                                  const planner::models::ObjectModel& object) {
  planner::closing::LiftTest lift_test(hand, object, planner::closing::LiftTestConfig{});
  for (const PendingLift& lift : lifts_) {
    detail::record_lift(result_, lift_test, hand, lift.grasp_X_ObjectHand, lift.posture,
                        lift.controller_holding, executed_, lift.dofs_stopped_on_object);
  }
}

// The controller for the session's devices; throws ConfigurationError for
// a bad configuration or model, std::runtime_error when bring-up fails.
std::unique_ptr<firmware::ControllerAssembly> make_assembly(
    const SessionOptions& options, const firmware::ControllerConfig& config,
    detail::SessionTime& time) {
  firmware::AssemblyOptions assembly_options;
  assembly_options.routing = firmware::SnapshotRouting::relayed;
  assembly_options.measurement = time.measurement();
  assembly_options.measurement.thread_allocations = options.thread_allocations;
  std::string error;
  auto assembly =
      firmware::ControllerAssembly::create(config, time.rt_clock(), assembly_options, error);
  if (!assembly) {
    // A model key may come from the file or the scenario's overlay: both named.
    const std::string file =
        options.config_path.empty() ? detail::default_config_path() : options.config_path;
    throw detail::ConfigurationError(file + " with scenario " + options.scenario.source + ": " +
                                     error);
  }
  return assembly;
}

SessionResult run_session(const SessionOptions& options, bool lockstep) {
  const Scenario& scenario = options.scenario;
  if (!options.html_path.empty()) {
    planner::report::check_page_path(options.html_path);
  }
  const auto wall_start = std::chrono::steady_clock::now();
  firmware::ControllerConfig config =
      detail::session_config(scenario, options.config_path, lockstep);
  std::unique_ptr<detail::SessionTime> time =
      lockstep ? detail::make_lockstep_time() : detail::make_realtime_time();
  SessionResult result = detail::start_result(scenario, config, time->mode());
  std::unique_ptr<firmware::ControllerAssembly> assembly = make_assembly(options, config, *time);
  const planner::models::HandModel& hand = assembly->planner().hand();
  const planner::models::ObjectModel& object = assembly->planner().object();
  // The simulated world decides where the object and the transmitter stand.
  const UserWorld world = detail::make_world(hand, object, config);
  config.mounting.X_WorldObject = world.X_WorldObject;
  config.mounting.X_WorldTracker = world.X_WorldTracker;

  planner::models::OdeThreadScope ode;
  time->start_time_line();
  detail::SessionDevices devices(scenario, hand, object, world, config, time->rt_clock());
  for (SteppedDevice* device : devices.stepped_devices()) {
    time->add_device(*device);
  }
  std::string error;
  if (!assembly->bring_up(devices.devices(), time->bring_up_clock(), error)) {
    throw std::runtime_error("simulated devices: " + error);
  }
  if (time->bring_up_clock().now_ns() >= kArmTimeNs) {
    throw std::runtime_error("device bring-up took longer than the fixed arming time");
  }
  SessionWorld world_side(options, *assembly, devices, result);

  // Arm at a fixed point of the time line, so scenario times count from it.
  // Memory is not locked: a simulator need not pin gigabytes.
  time->run_devices_until(kArmTimeNs);
  devices.rig().mark_arm_time();  // before the RT thread starts sending
  firmware::RtSetupReport rt_report;
  if (!assembly->arm(/*best_effort=*/true, rt_report)) {
    std::string why;
    for (const std::string& failure : rt_report.failures) {
      why += (why.empty() ? "" : "; ") + failure;
    }
    throw std::runtime_error("the controller could not arm: " + why);
  }
  result.rt_setup_failures = rt_report.failures;
  time->after_arm(config.threads, result.rt_setup_failures);
  const hal::TimeNs armed_ns = time->rt_clock().now_ns();
  const hal::TimeNs end_ns = kArmTimeNs + to_ns(scenario.duration_s);

  bool first = true;
  hal::TimeNs now_ns = armed_ns;
  for (;;) {
    now_ns = time->wait_for_world_turn();
    if (!first) {
      world_side.after_cycle(now_ns);
    }
    first = false;
    if (world_side.user_done() || now_ns >= end_ns) {
      break;
    }
    world_side.before_devices_step();
    time->step_devices();
    world_side.after_devices_step(time->bring_up_clock().now_ns());
    time->release_loop();
  }
  time->stop_loop();
  assembly->stop();  // RT thread first (motors then idled), then the planner
  world_side.run_lift_tests(hand, object);
  result.monitor = world_side.monitor();
  if (auto& recording = world_side.recording()) {
    const firmware::CycleStats& stats = assembly->session().cycle_stats();
    recording->set_cycle_histograms(stats.wake_latency, stats.compute);
  }

  const double run_s = to_s(now_ns - kArmTimeNs);
  devices.finish(result, run_s);
  detail::record_reaction(result);
  time->finish(result);
  detail::record_controller(result, assembly->report());
  result.simulated_s = run_s;
  const double armed_s = to_s(now_ns - armed_ns);
  result.measured_rate_hz = armed_s > 0.0 ? static_cast<double>(result.cycles) / armed_s : 0.0;
  devices.export_final_scene(options.export_scene_path);
  result.wall_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  if (const auto& recording = world_side.recording()) {
    // The summary as handsim prints it, with the expectations checked.
    SessionResult checked = result;
    (void)check_expectations(scenario.expect, checked);
    detail::write_html_report(options.html_path, *recording, checked, hand, object);
  }
  return result;
}

}  // namespace

SessionResult run_lockstep_session(const SessionOptions& options) {
  return run_session(options, /*lockstep=*/true);
}

SessionResult run_realtime_session(const SessionOptions& options) {
  return run_session(options, /*lockstep=*/false);
}

}  // namespace sim
