// Lockstep composition and main loop of a handsim session; see the header.
#include "sim/session_runner.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <memory>
#include <stdexcept>
#include <vector>

#include "drivers/barrett/hand_link.hpp"
#include "drivers/barrett/hand_setup.hpp"
#include "drivers/flock/flock_tracker.hpp"
#include "firmware/barrett_hand_actuator.hpp"
#include "firmware/control_loop.hpp"
#include "firmware/duration_histogram.hpp"
#include "firmware/flock_wrist_tracker.hpp"
#include "planner/closing/lift_test.hpp"
#include "planner/models/hand_loader.hpp"
#include "planner/models/object_set.hpp"
#include "planner/models/ode_thread.hpp"
#include "planner/online/online_grasp_planner.hpp"
#include "sim/barrett_hand_emulator.hpp"
#include "sim/bus_load_meter.hpp"
#include "sim/device_stepping_clock.hpp"
#include "sim/flock_tracker_simulator.hpp"
#include "sim/hand_object_physics.hpp"
#include "sim/replay_writer.hpp"
#include "sim/scene_export.hpp"
#include "sim/scripted_command_input.hpp"
#include "sim/scripted_user.hpp"
#include "sim/serial_pipe.hpp"
#include "sim/sim_controller_config.hpp"
#include "sim/simulated_clock.hpp"
#include "sim/virtual_can_bus.hpp"

namespace sim {

namespace {

constexpr hal::TimeNs kNsPerS = 1'000'000'000;
// Devices are brought up (Barrett wake-up and HI, Flock RTS reset: about 3.5 s
// of simulated time) before this; the loop arms here, so scenario times (fault
// injection, tracker silences) are counted from a fixed point.
constexpr hal::TimeNs kArmTimeNs = 6 * kNsPerS;
constexpr double kCanBitRate = 1'000'000.0;
// The transmitter stands this far from the object along world -x, so every
// wrist position of a scenario stays inside the 36-inch range in the
// forward hemisphere.
constexpr double kTrackerOffset_m = 0.45;

hal::TimeNs to_ns(double seconds) {
  return static_cast<hal::TimeNs>(std::llround(seconds * 1e9));
}
double to_s(hal::TimeNs ns) {
  return static_cast<double>(ns) * 1e-9;
}

// The planner's clock is the simulated one.
class PlannerClock final : public planner::MonotonicClock {
 public:
  explicit PlannerClock(const hal::Clock& clock) : clock_(clock) {}
  std::int64_t now_ns() const noexcept override { return clock_.now_ns(); }

 private:
  const hal::Clock& clock_;
};

const planner::online::GraspSolution* find_solution(
    const planner::online::SolutionSnapshot& snapshot, std::uint64_t id) {
  for (std::uint32_t i = 0; i < snapshot.solution_count; ++i) {
    if (snapshot.solutions[i].solution_id == id) {
      return &snapshot.solutions[i];
    }
  }
  return nullptr;
}

LiftOutcome lift_outcome(const planner::closing::LiftTestResult& result) {
  LiftOutcome outcome;
  outcome.held = result.held;
  outcome.max_displacement_m = result.max_displacement_m;
  outcome.max_rotation_rad = result.max_rotation_rad;
  outcome.initial_penetration_m = result.initial_penetration_m;
  outcome.held_per_direction = result.held_per_direction;
  return outcome;
}

}  // namespace

SessionResult run_lockstep_session(const SessionOptions& options) {
  const Scenario& scenario = options.scenario;
  const auto wall_start = std::chrono::steady_clock::now();
  SessionResult result;
  result.scenario = scenario.name;
  result.hand = scenario.hand;
  result.object = scenario.object;
  result.mode = "lockstep";
  result.seed = scenario.seed;

  const planner::models::HandModel hand = planner::models::load_hand(scenario.hand);
  const planner::models::ObjectModel object =
      planner::models::load_object_by_name_or_path(scenario.object);
  if (hand.dof_count() != 4 || hand.name() != "barrett") {
    throw std::runtime_error("hand '" + scenario.hand +
                             "': only the Barrett hand has a simulated CAN hand in this build");
  }

  // World: the object where its model puts it, the transmitter beside it.
  UserWorld world;
  world.X_WorldObject = object.X_WorldObject;
  world.center_Object = object.mass.center_of_mass_m;
  world.R_HandApproach = hand.X_HandApproach().linear();
  world.X_WorldTracker = planner::Pose::Identity();
  world.X_WorldTracker.translation() =
      object.X_WorldObject * world.center_Object - planner::Vector3(kTrackerOffset_m, 0.0, 0.0);

  // Time and devices.
  SimulatedClock time(0);
  DeviceSteppingClock clock(time);
  VirtualCanBus bus(2);
  BusLoadMeter host_bus(bus.endpoint(0));
  BarrettHandEmulator emulator(bus.endpoint(1), BarrettEmulatorConfig{});
  planner::models::OdeThreadScope ode;
  HandObjectPhysics physics(hand, object);
  emulator.set_contact_hook(&physics);

  ScriptedCommandInput commands(clock, 256);
  std::vector<planner::Vector3> approaches;
  for (const auto& from : scenario.approaches_from) {
    approaches.emplace_back(from[0], from[1], from[2]);
  }
  ScriptedUser user(scenario.user, approaches, world, commands);
  physics.set_hand_pose(user.X_ObjectHand());

  SerialPipe pipe(8192);
  FlockTrackerConfig tracker_config;
  tracker_config.seed = scenario.seed;
  tracker_config.position_noise_m = scenario.tracker.position_noise_m;
  tracker_config.angle_noise_rad = scenario.tracker.angle_noise_rad;
  tracker_config.byte_drop_probability = scenario.tracker.byte_drop_probability;
  for (const auto& silence : scenario.tracker.silences_s) {
    tracker_config.silences.push_back(
        {kArmTimeNs + to_ns(silence[0]), kArmTimeNs + to_ns(silence[1])});
  }
  FlockTrackerSimulator tracker_simulator(pipe.device_end(), user, tracker_config);
  tracker_simulator.follow_rts_of(pipe.device_end());
  clock.add_device(emulator);
  clock.add_device(tracker_simulator);

  // Configuration time: the real drivers bring the devices up.
  drivers::barrett::HandSetup setup(host_bus, clock);
  std::vector<drivers::barrett::NodeInfo> found;
  std::string problem;
  if (setup.bring_up(found, problem) != hal::Status::ok) {
    throw std::runtime_error("simulated Barrett hand: bring-up failed: " + problem);
  }
  if (setup.initialise_hand() != hal::Status::ok) {
    throw std::runtime_error("simulated Barrett hand: HI (initialise) failed");
  }
  const drivers::barrett::PropertyTable table = setup.hand_table();
  drivers::flock::FlockTracker flock(pipe.host_end(), clock, drivers::flock::TrackerConfig{});
  if (flock.start() != hal::Status::ok) {
    throw std::runtime_error("simulated Flock of Birds: start-up failed");
  }
  if (clock.now_ns() >= kArmTimeNs) {
    throw std::runtime_error("device bring-up took longer than the fixed arming time");
  }
  drivers::barrett::HandLink link(host_bus, clock, table, drivers::barrett::HandLinkConfig{});
  firmware::BarrettHandActuator actuator(link, host_bus, table, firmware::BarrettActuatorConfig{});
  firmware::FlockWristTracker wrist_tracker(flock);

  // The controller.
  const firmware::ControllerConfig config = controller_config_for(hand, world, scenario.rate_hz);
  firmware::WristPoseBox wrist_box;
  firmware::SnapshotBox planner_box;   // planner -> relay
  firmware::SnapshotBox firmware_box;  // relay -> RT loop
  firmware::TelemetryBox telemetry_box;
  auto log = std::make_unique<firmware::LogRing>();
  firmware::Lifecycle lifecycle(*log);
  firmware::ControlLoop loop(
      config, firmware::ControlLoopPorts{actuator, wrist_tracker, commands, wrist_box, firmware_box,
                                         telemetry_box, lifecycle, *log});

  // The planner, deterministic: fixed work per slice of simulated time.
  PlannerClock planner_clock(clock);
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
  const std::uint64_t bits_at_arm = host_bus.bits();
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
    physics.set_hand_pose(user.X_ObjectHand());
    physics.set_spread_rad(emulator.spread_angle_rad());
    clock.sleep_until_ns(next_release_ns);
    const hal::TimeNs now_ns = clock.now_ns();
    wake_latency.record(now_ns - next_release_ns);
    next_release_ns += period_ns;

    // Faults scheduled by the scenario.
    if (scenario.can.puck_silent_at_s && !puck_silenced &&
        now_ns >= kArmTimeNs + to_ns(*scenario.can.puck_silent_at_s)) {
      emulator.set_puck_silent(scenario.can.silent_puck, true);
      puck_silenced = true;
    }
    if (scenario.can.bus_off_at_s && !bus_off_injected &&
        now_ns >= kArmTimeNs + to_ns(*scenario.can.bus_off_at_s)) {
      bus.endpoint(0).inject_state(hal::CanBusState::bus_off);
      bus_off_injected = true;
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
                        ? find_solution(snapshot_seen, telemetry.selected_solution_id)
                        : nullptr;
    const BarrettPosture hand_now = barrett_posture(emulator);
    view.hand_dofs_rad = hand_now.dofs_rad;
    const UserEvents events = user.update(now_ns, view);
    if (events.close_pressed) {
      ++result.grasps_executed;
      if (!result.time_to_close_s) {
        result.time_to_close_s = to_s(now_ns - kArmTimeNs);
        if (const planner::online::GraspSolution* shown = user.shown_grasp()) {
          executed = *shown;
          result.epsilon = executed.epsilon;
          result.planned_closed_dofs_rad.assign(
              executed.closed_dofs_rad.begin(),
              executed.closed_dofs_rad.begin() + executed.dof_count);
          result.grasp_position_error_m =
              (planner::from_row_major(executed.X_ObjectHand).translation() -
               user.X_ObjectHand().translation())
                  .norm();
        }
      }
    }
    if (events.lift_done) {
      // Did the object come along? The lift test of planner/closing at the
      // executed grasp: the true wrist pose at the close and the emulated
      // hand's final joint angles (breakaway included).
      const BarrettPosture posture = barrett_posture(emulator);
      const bool hand_held = loop.interaction_state() == firmware::InteractionState::holding &&
                             lifecycle.state() == firmware::LifecycleState::armed;
      const planner::closing::LiftTestResult lift =
          lift_test.run(user.grasp_X_ObjectHand(), posture.dofs_rad, posture.breakaway_at_rad);
      const bool held = hand_held && lift.held;
      result.grasps_held += held ? 1U : 0U;
      if (!result.lift_test) {
        result.lift_test = lift_outcome(lift);
        result.grasp_held = held;
        result.executed_dofs_rad.assign(posture.dofs_rad.begin(), posture.dofs_rad.end());
        if (executed.dof_count == hand.dof_count()) {
          // The planner's closed posture has no breakaway record here; the
          // comparison is indicative.
          const std::vector<double> no_breakaway(hand.dof_count(), std::nan(""));
          result.planned_lift_test = lift_outcome(lift_test.run(
              planner::from_row_major(executed.X_ObjectHand),
              std::span<const double>(executed.closed_dofs_rad.data(), executed.dof_count),
              no_breakaway));
        }
      }
    }

    // The planner's fixed work for this slice of simulated time.
    if (now_ns >= next_slice_ns) {
      planner.run_deterministic_slice();
      planner_results_visible_ns = now_ns + slice_ns;
      next_slice_ns += slice_ns;
    }
    log->drain(drained);

    if (replay.is_open() && result.cycles % 10 == 0) {
      const BarrettPosture posture = barrett_posture(emulator);
      replay.write(to_s(now_ns - kArmTimeNs), user.X_ObjectHand(), posture.dofs_rad, telemetry,
                   lifecycle.state(), view.selected);
    }
    if (options.progress && now_ns >= next_progress_ns) {
      next_progress_ns += kNsPerS;
      // How far the fingers are from the pre-shape the user is going for.
      double preshape_error_rad = 0.0;
      if (const planner::online::GraspSolution* shown = user.shown_grasp()) {
        for (std::uint32_t dof = 0; dof < shown->dof_count && dof < 4; ++dof) {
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
  result.approaches_tried = user.approaches_tried();
  result.user_gave_up = user.gave_up();
  result.overruns = overruns;
  result.wall_cycles_over_period = wall_over_period;
  result.compute_us_p999 = static_cast<double>(compute_wall.percentile_ns(0.999)) * 1e-3;
  result.compute_us_max = static_cast<double>(compute_wall.max_ns()) * 1e-3;
  result.latency_us_p99 = static_cast<double>(wake_latency.percentile_ns(0.99)) * 1e-3;
  if (options.thread_allocations != nullptr) {
    result.allocations_after_arm = allocations;
  }
  const hal::CanCounters can = host_bus.counters();
  result.has_can = true;
  result.can_frames_tx = can.frames_tx;
  result.can_frames_rx = can.frames_rx;
  const double run_s = to_s(clock.now_ns() - kArmTimeNs);
  result.can_bus_load =
      run_s > 0.0 ? static_cast<double>(host_bus.bits() - bits_at_arm) / (kCanBitRate * run_s)
                  : 0.0;
  const drivers::flock::TrackerCounters tracker = flock.counters();
  result.tracker_records = tracker.parser.records;
  result.tracker_resyncs = tracker.parser.resyncs;
  result.tracker_rejected_bytes = tracker.parser.bytes_dropped;
  result.lifecycle = std::string(firmware::to_string(lifecycle.state()));
  if (lifecycle.state() == firmware::LifecycleState::fault) {
    result.fault_reason = std::string(firmware::to_string(lifecycle.fault_reason()));
  }
  result.interaction = std::string(firmware::to_string(loop.interaction_state()));
  result.close_refused = telemetry.close_refused;
  result.motors_stopped = true;
  for (std::size_t puck = 0; puck < barrett::kPuckCount; ++puck) {
    const bool silent = puck_silenced && puck == scenario.can.silent_puck;
    if (!silent && emulator.property(puck, barrett::prop::MODE) !=
                       static_cast<std::int32_t>(barrett::Mode::idle)) {
      result.motors_stopped = false;
    }
  }
  result.close_commands = telemetry.close_commands;
  const auto counters = planner.pipeline().counters();
  result.planner_slices = counters.slices;
  result.stage1_steps = counters.stage1_steps;
  result.stage2_closings = counters.stage2_closings;
  result.stage2_accepted = counters.stage2_accepted;
  result.simulated_s = run_s;

  if (!options.export_scene_path.empty()) {
    const BarrettPosture posture = barrett_posture(emulator);
    export_scene_obj(options.export_scene_path, hand, object, user.X_ObjectHand(), posture.dofs_rad,
                     posture.breakaway_at_rad);
  }
  result.wall_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  return result;
}

}  // namespace sim
