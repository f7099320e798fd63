// The one runner of a handsim session, lockstep or realtime: the controller
// assembly (the same as handctl's) over the simulated devices, the scripted
// user, and the loop of session_time.hpp; see session_runner.hpp.
#include "sim/session_runner.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "firmware/controller_assembly.hpp"
#include "planner/closing/lift_test.hpp"
#include "planner/models/ode_thread.hpp"
#include "session_config.hpp"
#include "session_devices.hpp"
#include "session_parts.hpp"
#include "session_time.hpp"
#include "sim/replay_writer.hpp"
#include "sim/scripted_user.hpp"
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
        slice_ns_(to_ns(assembly.config().planner.slice_s)) {
    lifts_.reserve(scenario_.user.cycles + 1);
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

  // After the loop stopped: the lift tests of the grasps the user lifted.
  void run_lift_tests(const planner::models::HandModel& hand,
                      const planner::models::ObjectModel& object);

 private:
  void progress(hal::TimeNs now_ns, const HandPosture& hand_now);
  void inject_faults_and_gestures(hal::TimeNs now_ns) noexcept;
  void watch_for_jumps(const HandPosture& hand_now) noexcept;

  const SessionOptions& options_;
  const Scenario& scenario_;
  firmware::ControllerAssembly& assembly_;
  firmware::ControllerPlanner& planner_;
  SimulatedHandRig& rig_;
  ScriptedUser& user_;
  ScriptedCommandInput& commands_;
  SessionResult& result_;
  ReplayWriter replay_;
  hal::TimeNs slice_ns_;
  hal::TimeNs next_slice_ns_ = kArmTimeNs;
  hal::TimeNs results_visible_ns_ = kArmTimeNs;
  hal::TimeNs next_progress_ns_ = kArmTimeNs + kNsPerS;
  hal::TimeNs next_replay_ns_ = kArmTimeNs + kReplayPeriodNs;
  firmware::ControlTelemetry telemetry_{};
  planner::online::SolutionSnapshot snapshot_seen_{};  // the relay's copy, the user's "screen"
  planner::online::GraspSolution executed_{};          // the grasp the user closed on first
  std::vector<PendingLift> lifts_;
  bool puck_silenced_ = false;
  bool bus_off_injected_ = false;
  bool puck_back_ = false;
  bool bus_recovered_ = false;
  std::size_t gestures_made_ = 0;
  std::optional<HandPosture> previous_posture_;  // after the first recovery
  std::array<firmware::LogRecord, 64> drained_{};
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
  UserView view;
  view.state = telemetry_.interaction;
  view.selected = telemetry_.has_selection
                      ? detail::find_solution(snapshot_seen_, telemetry_.selected_solution_id)
                      : nullptr;
  const HandPosture hand_now = rig_.posture();
  watch_for_jumps(hand_now);
  view.hand_dofs_rad = hand_now.dofs();
  const UserEvents events = user_.update(now_ns, view);
  if (events.close_pressed) {
    detail::record_close(result_, now_ns, user_, executed_);
  }
  if (events.lift_done && lifts_.size() < lifts_.capacity()) {
    const bool holding = telemetry_.interaction == firmware::InteractionState::holding &&
                         assembly_.lifecycle().state() == firmware::LifecycleState::armed;
    lifts_.push_back(
        {user_.grasp_X_ObjectHand(), hand_now, holding, rig_.dofs_stopped_on_object()});
  }
  // Lockstep: the planner's fixed work for this slice of simulated time.
  if (planner_.lockstep() && now_ns >= next_slice_ns_) {
    planner_.run_deterministic_slice();
    results_visible_ns_ = now_ns + slice_ns_;
    next_slice_ns_ += slice_ns_;
  }
  assembly_.log().drain(drained_);
  if (replay_.is_open() && now_ns >= next_replay_ns_) {
    next_replay_ns_ += kReplayPeriodNs;
    replay_.write(to_s(now_ns - kArmTimeNs), user_.X_ObjectHand(), hand_now.dofs(), telemetry_,
                  assembly_.lifecycle().state(), view.selected);
  }
  if (options_.progress && now_ns >= next_progress_ns_) {
    next_progress_ns_ += kNsPerS;
    progress(now_ns, hand_now);
  }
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

void SessionWorld::inject_faults_and_gestures(hal::TimeNs now_ns) noexcept {
  const CanFaults& can = scenario_.can;
  auto due = [&](const std::optional<double>& at_s, bool done) {
    return at_s && !done && now_ns >= kArmTimeNs + to_ns(*at_s);
  };
  if (due(can.puck_silent_at_s, puck_silenced_)) {
    puck_silenced_ = rig_.silence_puck(can.silent_puck);
  }
  if (due(can.bus_off_at_s, bus_off_injected_)) {
    bus_off_injected_ = rig_.inject_bus_off();
  }
  if (due(can.puck_back_at_s, puck_back_)) {
    puck_back_ = rig_.unsilence_puck();
  }
  if (due(can.bus_recovered_at_s, bus_recovered_)) {
    bus_recovered_ = rig_.end_bus_off();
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
    (void)planner_.relay_newest(snapshot_seen_);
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

  const double run_s = to_s(now_ns - kArmTimeNs);
  devices.finish(result, run_s);
  time->finish(result);
  detail::record_controller(result, assembly->report());
  result.simulated_s = run_s;
  const double armed_s = to_s(now_ns - armed_ns);
  result.measured_rate_hz = armed_s > 0.0 ? static_cast<double>(result.cycles) / armed_s : 0.0;
  devices.export_final_scene(options.export_scene_path);
  result.wall_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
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
