// Lockstep composition and main loop of a handsim session; see the header.
#include "sim/session_runner.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <memory>

#include "firmware/control_loop.hpp"
#include "firmware/controller_planner.hpp"
#include "firmware/duration_histogram.hpp"
#include "planner/closing/lift_test.hpp"
#include "planner/models/hand_loader.hpp"
#include "planner/models/object_set.hpp"
#include "planner/models/ode_thread.hpp"
#include "planner/online/online_grasp_planner.hpp"
#include "session_devices.hpp"
#include "session_parts.hpp"
#include "sim/device_stepping_clock.hpp"
#include "sim/replay_writer.hpp"
#include "sim/scripted_user.hpp"
#include "sim/sim_controller_config.hpp"
#include "sim/simulated_clock.hpp"
#include "sim/simulated_hand_rig.hpp"

namespace sim {

using detail::kArmTimeNs;
using detail::kNsPerS;
using detail::to_ns;
using detail::to_s;

SessionResult run_lockstep_session(const SessionOptions& options) {
  const Scenario& scenario = options.scenario;
  const auto wall_start = std::chrono::steady_clock::now();
  SessionResult result = detail::start_result(scenario, "lockstep");

  const planner::models::HandModel hand = planner::models::load_hand(scenario.hand);
  const planner::models::ObjectModel object =
      planner::models::load_object_by_name_or_path(scenario.object);
  const UserWorld world = detail::make_world(hand, object);
  const firmware::ControllerConfig config = controller_config_for(hand, world, scenario.rate_hz);

  // Time and devices.
  SimulatedClock time(0);
  DeviceSteppingClock clock(time);
  planner::models::OdeThreadScope ode;
  detail::SessionDevices devices(scenario, hand, object, world, config, clock, clock);
  for (SteppedDevice* device : devices.stepped_devices()) {
    clock.add_device(*device);
  }
  SimulatedHandRig& rig = devices.rig();
  ScriptedUser& user = devices.user();

  // Configuration time: the real drivers bring the devices up.
  devices.bring_up();

  // The controller.
  firmware::WristPoseBox wrist_box;
  firmware::SnapshotBox planner_box;   // planner -> relay
  firmware::SnapshotBox firmware_box;  // relay -> RT loop
  firmware::TelemetryBox telemetry_box;
  auto log = std::make_unique<firmware::LogRing>();
  firmware::Lifecycle lifecycle(*log);
  firmware::ControlLoop loop(
      config,
      firmware::ControlLoopPorts{rig.actuator(), devices.wrist_tracker(), devices.commands(),
                                 wrist_box, firmware_box, telemetry_box, lifecycle, *log});

  // The planner, deterministic: fixed work per slice of simulated time.
  firmware::HalMonotonicClock planner_clock(clock);
  planner::online::OnlineGraspPlannerConfig planner_config;
  planner_config.tester_count = 1;
  planner_config.seed = scenario.seed;
  planner_config.pipeline.X_WristHand = config.mounting.X_WristHand;
  planner_config.pipeline.deterministic_stage1_steps = scenario.planner.stage1_steps_per_slice;
  planner_config.pipeline.deterministic_tests = scenario.planner.tests_per_slice;
  planner::online::OnlineGraspPlanner planner(hand, object, planner_config, planner_clock,
                                              wrist_box, planner_box, user.X_ObjectHand());
  planner::closing::LiftTest lift_test(hand, object, planner::closing::LiftTestConfig{});

  ReplayWriter replay(options.replay_path);

  // Arm.
  clock.sleep_until_ns(kArmTimeNs);
  lifecycle.configure(clock.now_ns());
  lifecycle.arm(clock.now_ns());
  rig.mark_arm_time();
  const hal::TimeNs period_ns = to_ns(1.0 / scenario.rate_hz);
  const hal::TimeNs slice_ns = to_ns(scenario.planner.slice_s);
  const hal::TimeNs end_ns = kArmTimeNs + to_ns(scenario.duration_s);
  hal::TimeNs next_release_ns = kArmTimeNs + period_ns;
  hal::TimeNs next_slice_ns = kArmTimeNs;
  hal::TimeNs planner_results_visible_ns = kArmTimeNs;
  hal::TimeNs next_progress_ns = kArmTimeNs + kNsPerS;
  firmware::DurationHistogram compute_wall(100);  // 0.1 us bins
  firmware::DurationHistogram wake_latency(1'000);
  std::uint64_t allocations = 0;
  std::uint64_t overruns = 0;
  std::uint64_t wall_over_period = 0;
  planner::online::SolutionSnapshot snapshot_seen{};  // the relay's copy, for the user
  bool puck_silenced = false;
  bool bus_off_injected = false;
  planner::online::GraspSolution executed{};  // the grasp the user closed on first
  std::array<firmware::LogRecord, 64> drained{};

  while (clock.now_ns() < end_ns) {
    // The wrist holds still within a cycle; the physics sees it before the
    // devices step.
    rig.set_hand_pose(user.X_ObjectHand());
    clock.sleep_until_ns(next_release_ns);
    const hal::TimeNs now_ns = clock.now_ns();
    wake_latency.record(now_ns - next_release_ns);
    next_release_ns += period_ns;

    // Faults scheduled by the scenario.
    if (scenario.can.puck_silent_at_s && !puck_silenced &&
        now_ns >= kArmTimeNs + to_ns(*scenario.can.puck_silent_at_s)) {
      puck_silenced = rig.silence_puck(scenario.can.silent_puck);
    }
    if (scenario.can.bus_off_at_s && !bus_off_injected &&
        now_ns >= kArmTimeNs + to_ns(*scenario.can.bus_off_at_s)) {
      bus_off_injected = rig.inject_bus_off();
    }

    // Relay the newest planner snapshot to the loop, keeping a copy for the
    // user's "screen".
    // A slice's results become visible one slice after it started: the
    // planner needs that much time for the work, so lockstep does not show
    // solutions earlier than a real planner would.
    const planner::online::SolutionSnapshot* fresh =
        now_ns >= planner_results_visible_ns ? planner_box.read() : nullptr;
    if (fresh != nullptr) {
      if (fresh->sequence != snapshot_seen.sequence) {
        snapshot_seen = *fresh;
        firmware_box.write(snapshot_seen);
      }
    }

    // The RT cycle, measured.
    const std::uint64_t allocations_before =
        options.thread_allocations != nullptr ? options.thread_allocations() : 0;
    const auto cycle_start = std::chrono::steady_clock::now();
    loop.run_cycle(now_ns);
    const auto cycle_end = std::chrono::steady_clock::now();
    if (options.thread_allocations != nullptr) {
      allocations += options.thread_allocations() - allocations_before;
    }
    const std::int64_t compute_ns =
        std::chrono::duration_cast<std::chrono::nanoseconds>(cycle_end - cycle_start).count();
    compute_wall.record(compute_ns);
    // On the loop's (simulated) clock a cycle takes no time, so it never
    // overruns; a cycle whose wall-clock compute exceeded the period would
    // have overrun on the real clock (or the host preempted us): counted apart.
    const hal::TimeNs cycle_end_sim_ns = clock.now_ns();
    if (cycle_end_sim_ns > next_release_ns) {
      ++overruns;
    }
    if (compute_ns > period_ns) {
      ++wall_over_period;
    }
    loop.set_cycle_measurements(overruns, compute_ns, compute_wall.max_ns());
    ++result.cycles;

    const firmware::ControlTelemetry& telemetry = loop.telemetry();
    if (!result.time_to_first_preshape_s &&
        telemetry.interaction == firmware::InteractionState::preshape) {
      result.time_to_first_preshape_s = to_s(now_ns - kArmTimeNs);
    }

    // The user reacts to what the controller shows.
    UserView view;
    view.state = telemetry.interaction;
    view.selected = telemetry.has_selection
                        ? detail::find_solution(snapshot_seen, telemetry.selected_solution_id)
                        : nullptr;
    const HandPosture hand_now = rig.posture();
    view.hand_dofs_rad = hand_now.dofs();
    const UserEvents events = user.update(now_ns, view);
    if (events.close_pressed) {
      detail::record_close(result, now_ns, user, executed);
    }
    if (events.lift_done) {
      const bool hand_held = loop.interaction_state() == firmware::InteractionState::holding &&
                             lifecycle.state() == firmware::LifecycleState::armed;
      detail::record_lift(result, lift_test, hand, user.grasp_X_ObjectHand(), hand_now, hand_held,
                          executed, rig.dofs_stopped_on_object());
    }

    // The planner's fixed work for this slice of simulated time.
    if (now_ns >= next_slice_ns) {
      planner.run_deterministic_slice();
      planner_results_visible_ns = now_ns + slice_ns;
      next_slice_ns += slice_ns;
    }
    log->drain(drained);

    if (replay.is_open() && result.cycles % 10 == 0) {
      replay.write(to_s(now_ns - kArmTimeNs), user.X_ObjectHand(), hand_now.dofs(), telemetry,
                   lifecycle.state(), view.selected);
    }
    if (options.progress && now_ns >= next_progress_ns) {
      next_progress_ns += kNsPerS;
      // How far the fingers are from the pre-shape the user is going for.
      double preshape_error_rad = 0.0;
      if (const planner::online::GraspSolution* shown = user.shown_grasp()) {
        for (std::uint32_t dof = 0; dof < shown->dof_count && dof < hand_now.dof_count; ++dof) {
          preshape_error_rad = std::max(
              preshape_error_rad, std::abs(hand_now.dofs_rad[dof] - shown->pregrasp_dofs_rad[dof]));
        }
      }
      char line[240];
      std::snprintf(
          line, sizeof line,
          "t=%5.1f s  hand %-9s solutions %2u  to grasp %.3f m  pre-shape error %.3f rad  user %s",
          to_s(now_ns - kArmTimeNs),
          std::string(firmware::to_string(telemetry.interaction)).c_str(), telemetry.solution_count,
          telemetry.selected_translation_m, preshape_error_rad, to_string(user.phase()));
      options.progress(line);
    }
    if (user.phase() == UserPhase::done) {
      break;
    }
  }

  // Measurements.
  const firmware::ControlTelemetry& telemetry = loop.telemetry();
  result.overruns = overruns;
  result.wall_cycles_over_period = wall_over_period;
  result.compute_us_p999 = static_cast<double>(compute_wall.percentile_ns(0.999)) * 1e-3;
  result.compute_us_max = static_cast<double>(compute_wall.max_ns()) * 1e-3;
  result.latency_us_p99 = static_cast<double>(wake_latency.percentile_ns(0.99)) * 1e-3;
  if (options.thread_allocations != nullptr) {
    result.allocations_after_arm = allocations;
  }
  const double run_s = to_s(clock.now_ns() - kArmTimeNs);
  devices.finish(result, run_s);
  detail::record_controller_and_planner(result, lifecycle, loop.interaction_state(), telemetry,
                                        planner.pipeline().counters());
  result.simulated_s = run_s;
  result.measured_rate_hz = run_s > 0.0 ? static_cast<double>(result.cycles) / run_s : 0.0;

  devices.export_final_scene(options.export_scene_path);
  result.wall_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  return result;
}

}  // namespace sim
