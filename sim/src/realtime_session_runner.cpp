// Realtime composition of a handsim session: the same firmware, planner and
// simulated devices as lockstep, but on the real monotonic clock. The RT loop
// runs in firmware's ControllerSession (PeriodicDriver on its own thread from
// the thread table, best effort: no SCHED_FIFO or pinning needed), the planner
// on its own threads (stage 1 and one tester), and this thread is the
// simulated world: every 1 ms of wall time it steps the devices, relays the
// planner's snapshots to the loop and lets the user react.
#include <pthread.h>
#include <sched.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "drivers/linux/posix_clock.hpp"
#include "firmware/control_loop.hpp"
#include "firmware/controller_planner.hpp"
#include "firmware/controller_session.hpp"
#include "firmware/duration_histogram.hpp"
#include "firmware/planner_service.hpp"
#include "planner/closing/lift_test.hpp"
#include "planner/models/hand_loader.hpp"
#include "planner/models/object_set.hpp"
#include "planner/models/ode_thread.hpp"
#include "planner/online/online_grasp_planner.hpp"
#include "session_devices.hpp"
#include "session_parts.hpp"
#include "sim/replay_writer.hpp"
#include "sim/scripted_user.hpp"
#include "sim/session_runner.hpp"
#include "sim/session_wall_clock.hpp"
#include "sim/sim_controller_config.hpp"
#include "sim/simulated_hand_rig.hpp"
#include "sim/wall_stepping_clock.hpp"

namespace sim {

namespace {

using detail::kArmTimeNs;
using detail::kNsPerS;
using detail::to_ns;
using detail::to_s;

constexpr hal::TimeNs kWorldTickNs = 1'000'000;

// The on-line planner behind firmware's PlannerService, with the loop's
// snapshot box fed by this thread's relay (as in lockstep, so the user sees
// exactly the snapshot the loop selects from).
class RelayedPlanner final : public firmware::PlannerService {
 public:
  RelayedPlanner(planner::online::OnlineGraspPlanner& planner, firmware::WristPoseBox& wrist_box,
                 firmware::SnapshotBox& loop_box) noexcept
      : planner_(planner), wrist_box_(wrist_box), loop_box_(loop_box) {}
  firmware::WristPoseBox& wrist_box() noexcept override { return wrist_box_; }
  firmware::SnapshotBox& snapshot_box() noexcept override { return loop_box_; }
  bool start(planner::online::Executor& executor) override {
    if (planner_.start(executor)) {
      return true;
    }
    planner_.stop();
    return false;
  }
  void stop() noexcept override { planner_.stop(); }

 private:
  planner::online::OnlineGraspPlanner& planner_;
  firmware::WristPoseBox& wrist_box_;
  firmware::SnapshotBox& loop_box_;
};

// Forwards to the rig's actuator and counts the RT thread's allocations
// between its first and its newest cycle (read_feedback comes first in every
// cycle), since the caller's counter only sees the calling thread.
class AllocationProbe final : public firmware::HandActuator {
 public:
  AllocationProbe(firmware::HandActuator& inner, std::uint64_t (*thread_allocations)() noexcept)
      : inner_(inner), thread_allocations_(thread_allocations) {}

  std::size_t dof_count() const noexcept override { return inner_.dof_count(); }
  hal::Status set_position_targets(std::span<const double> targets_rad) noexcept override {
    return inner_.set_position_targets(targets_rad);
  }
  hal::Status close_with_torque_stop(double torque_limit_nm) noexcept override {
    return inner_.close_with_torque_stop(torque_limit_nm);
  }
  hal::Status hold() noexcept override { return inner_.hold(); }
  hal::Status stop() noexcept override { return inner_.stop(); }
  hal::Status read_feedback(firmware::HandFeedback& feedback) noexcept override {
    if (thread_allocations_ != nullptr) {
      const std::uint64_t count = thread_allocations_();
      if (!counting_) {
        first_ = count;
        counting_ = true;
      }
      allocations_.store(count - first_, std::memory_order_relaxed);
    }
    return inner_.read_feedback(feedback);
  }
  firmware::ActuatorHealth health() const noexcept override { return inner_.health(); }

  std::optional<std::uint64_t> allocations() const noexcept {
    if (thread_allocations_ == nullptr) {
      return std::nullopt;
    }
    return allocations_.load(std::memory_order_relaxed);
  }

 private:
  firmware::HandActuator& inner_;
  std::uint64_t (*thread_allocations_)() noexcept;
  bool counting_ = false;
  std::uint64_t first_ = 0;
  std::atomic<std::uint64_t> allocations_{0};
};

// The simulated devices must answer like hardware, within the Barrett
// driver's 10 ms reply deadline, so this thread keeps off the planner's CPUs
// and runs just below the RT loop's priority: measured on a loaded 2-core
// machine, unpinned the devices stepped up to 23 ms late and pinned at
// normal priority up to 12 ms, and the loop latched actuator_not_answering.
// It shares the RT loop's CPU, where the loop takes tens of microseconds per
// cycle. Best effort: a refusal goes into the report.
void make_device_thread_timely(const firmware::ThreadTable& threads,
                               std::vector<std::string>& failures) {
  const firmware::ThreadSpec& rt = firmware::thread_spec(threads, firmware::ThreadRole::rt_loop);
  if (rt.policy == firmware::SchedulingPolicy::fifo && rt.priority > 1) {
    sched_param param{};
    param.sched_priority = rt.priority - 1;
    const int error = pthread_setschedparam(pthread_self(), SCHED_FIFO, &param);
    if (error != 0) {
      failures.push_back("device thread: SCHED_FIFO " + std::to_string(param.sched_priority) +
                         " refused: " + std::strerror(error));
    }
  }
  const int cpu = rt.cpu;
  if (cpu < 0) {
    return;
  }
  cpu_set_t set;
  CPU_ZERO(&set);
  CPU_SET(static_cast<unsigned>(cpu), &set);
  const int error = pthread_setaffinity_np(pthread_self(), sizeof set, &set);
  if (error != 0) {
    failures.push_back("device thread: CPU " + std::to_string(cpu) +
                       " refused: " + std::strerror(error));
  }
}

// A lift the user finished: tested after the run, so the world thread never
// stops stepping the devices for the ODE lift test.
struct PendingLift {
  planner::Pose grasp_X_ObjectHand;
  HandPosture posture;
  bool controller_holding = false;
  std::optional<std::uint32_t> dofs_stopped_on_object;
};

}  // namespace

SessionResult run_realtime_session(const SessionOptions& options) {
  const Scenario& scenario = options.scenario;
  const auto wall_start = std::chrono::steady_clock::now();
  SessionResult result = detail::start_result(scenario, "realtime");

  const planner::models::HandModel hand = planner::models::load_hand(scenario.hand);
  const planner::models::ObjectModel object =
      planner::models::load_object_by_name_or_path(scenario.object);
  const UserWorld world = detail::make_world(hand, object);
  const firmware::ControllerConfig config = controller_config_for(hand, world, scenario.rate_hz);

  // Time: the real monotonic clock, counted from here.
  drivers::PosixClock posix;
  SessionWallClock clock(posix);
  WallSteppingClock device_clock(clock, kWorldTickNs);
  planner::models::OdeThreadScope ode;
  detail::SessionDevices devices(scenario, hand, object, world, config, clock, device_clock);
  for (SteppedDevice* device : devices.stepped_devices()) {
    device_clock.add_device(*device);
  }
  SimulatedHandRig& rig = devices.rig();
  ScriptedUser& user = devices.user();

  // Configuration time: the real drivers bring the devices up while this
  // thread keeps them running. The Flock driver sleeps only in start(); later
  // the RT thread just reads the time.
  devices.bring_up();
  AllocationProbe actuator(rig.actuator(), options.thread_allocations);

  // The planner on its own threads, free-running on the session's clock.
  firmware::WristPoseBox wrist_box;
  firmware::SnapshotBox planner_box;  // planner -> relay
  firmware::SnapshotBox loop_box;     // relay -> RT loop
  firmware::HalMonotonicClock planner_clock(clock);
  planner::online::OnlineGraspPlannerConfig planner_config;
  planner_config.tester_count = config.planner.tester_threads;
  planner_config.seed = scenario.seed;
  planner_config.pipeline.X_WristHand = config.mounting.X_WristHand;
  planner_config.pipeline.slice_period_ns = to_ns(scenario.planner.slice_s);
  planner::online::OnlineGraspPlanner planner(hand, object, planner_config, planner_clock,
                                              wrist_box, planner_box, user.X_ObjectHand());
  RelayedPlanner planner_service(planner, wrist_box, loop_box);
  planner::closing::LiftTest lift_test(hand, object, planner::closing::LiftTestConfig{});

  auto log = std::make_unique<firmware::LogRing>();
  firmware::Lifecycle lifecycle(*log);
  firmware::ControllerSession session(
      config, firmware::ControllerDevices{actuator, devices.wrist_tracker(), devices.commands()},
      planner_service, clock, lifecycle, *log);
  ReplayWriter replay(options.replay_path);
  std::vector<PendingLift> lifts;
  lifts.reserve(scenario.user.cycles + 1);

  // Arm at the same point of the time line as lockstep. Memory is not
  // locked: a simulator on a shared machine need not pin gigabytes, and
  // without privileges mlockall would only fail.
  device_clock.sleep_until_ns(kArmTimeNs);
  rig.mark_arm_time();  // before the RT thread starts sending
  firmware::RtSetupReport rt_report;
  if (!session.arm(/*best_effort=*/true, rt_report)) {
    std::string why;
    for (const std::string& failure : rt_report.failures) {
      why += (why.empty() ? "" : "; ") + failure;
    }
    throw std::runtime_error("realtime session could not arm: " + why);
  }
  result.rt_setup_failures = rt_report.failures;
  make_device_thread_timely(config.threads, result.rt_setup_failures);
  const hal::TimeNs armed_ns = clock.now_ns();

  const hal::TimeNs end_ns = kArmTimeNs + to_ns(scenario.duration_s);
  hal::TimeNs next_tick_ns = armed_ns + kWorldTickNs;
  hal::TimeNs next_progress_ns = kArmTimeNs + kNsPerS;
  hal::TimeNs next_replay_ns = kArmTimeNs;
  planner::online::SolutionSnapshot snapshot_seen{};
  firmware::ControlTelemetry telemetry{};
  bool puck_silenced = false;
  bool bus_off_injected = false;
  planner::online::GraspSolution executed{};
  std::array<firmware::LogRecord, 64> drained{};

  firmware::DurationHistogram world_late(1'000);
  firmware::DurationHistogram step_time(1'000);
  while (clock.now_ns() < end_ns) {
    (void)clock.sleep_until_ns(next_tick_ns);
    const hal::TimeNs now_ns = clock.now_ns();
    world_late.record(now_ns - next_tick_ns);
    // Late (host load): the next tick a full tick from now, so a thread that
    // cannot keep up still sleeps (it may run SCHED_FIFO) instead of spinning.
    next_tick_ns = std::max(next_tick_ns + kWorldTickNs, now_ns + kWorldTickNs / 2);
    rig.set_hand_pose(user.X_ObjectHand());
    device_clock.step_devices();
    step_time.record(clock.now_ns() - now_ns);

    if (scenario.can.puck_silent_at_s && !puck_silenced &&
        now_ns >= kArmTimeNs + to_ns(*scenario.can.puck_silent_at_s)) {
      puck_silenced = rig.silence_puck(scenario.can.silent_puck);
    }
    if (scenario.can.bus_off_at_s && !bus_off_injected &&
        now_ns >= kArmTimeNs + to_ns(*scenario.can.bus_off_at_s)) {
      bus_off_injected = rig.inject_bus_off();
    }

    if (const planner::online::SolutionSnapshot* fresh = planner_box.read();
        fresh != nullptr && fresh->sequence != snapshot_seen.sequence) {
      snapshot_seen = *fresh;
      loop_box.write(snapshot_seen);
    }
    if (const firmware::ControlTelemetry* fresh = session.telemetry_box().read();
        fresh != nullptr) {
      telemetry = *fresh;
    }
    if (!result.time_to_first_preshape_s &&
        telemetry.interaction == firmware::InteractionState::preshape) {
      result.time_to_first_preshape_s = to_s(now_ns - kArmTimeNs);
    }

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
    if (events.lift_done && lifts.size() < lifts.capacity()) {
      const bool holding = telemetry.interaction == firmware::InteractionState::holding &&
                           lifecycle.state() == firmware::LifecycleState::armed;
      lifts.push_back({user.grasp_X_ObjectHand(), hand_now, holding, rig.dofs_stopped_on_object()});
    }
    log->drain(drained);

    if (replay.is_open() && now_ns >= next_replay_ns) {
      next_replay_ns += to_ns(0.02);
      replay.write(to_s(now_ns - kArmTimeNs), user.X_ObjectHand(), hand_now.dofs(), telemetry,
                   lifecycle.state(), view.selected);
    }
    if (options.progress && now_ns >= next_progress_ns) {
      next_progress_ns += kNsPerS;
      char line[200];
      std::snprintf(line, sizeof line,
                    "t=%5.1f s  hand %-9s solutions %2u  to grasp %.3f m  rt cycles %llu  user %s",
                    to_s(now_ns - kArmTimeNs),
                    std::string(firmware::to_string(telemetry.interaction)).c_str(),
                    telemetry.solution_count, telemetry.selected_translation_m,
                    static_cast<unsigned long long>(telemetry.cycle), to_string(user.phase()));
      options.progress(line);
    }
    if (user.phase() == UserPhase::done) {
      break;
    }
  }
  // RT thread first (the motors are left as the loop left them), then the planner.
  const hal::TimeNs stopped_ns = clock.now_ns();
  session.stop();

  for (const PendingLift& lift : lifts) {
    detail::record_lift(result, lift_test, hand, lift.grasp_X_ObjectHand, lift.posture,
                        lift.controller_holding, executed, lift.dofs_stopped_on_object);
  }

  // Measurements (the RT thread has been joined).
  const firmware::CycleStats& stats = session.cycle_stats();
  result.cycles = stats.cycles;
  result.overruns = stats.overruns;
  result.missed_releases = stats.missed_releases;
  result.compute_us_p999 = static_cast<double>(stats.compute.percentile_ns(0.999)) * 1e-3;
  result.compute_us_max = static_cast<double>(stats.compute.max_ns()) * 1e-3;
  result.latency_us_p99 = static_cast<double>(stats.wake_latency.percentile_ns(0.99)) * 1e-3;
  result.latency_us_max = static_cast<double>(stats.wake_latency.max_ns()) * 1e-3;
  const double armed_s = to_s(stopped_ns - armed_ns);
  result.measured_rate_hz = armed_s > 0.0 ? static_cast<double>(stats.cycles) / armed_s : 0.0;
  result.allocations_after_arm = actuator.allocations();
  result.device_step_late_us_p99 = static_cast<double>(world_late.percentile_ns(0.99)) * 1e-3;
  result.device_step_late_us_max = static_cast<double>(world_late.max_ns()) * 1e-3;
  result.device_step_us_p99 = static_cast<double>(step_time.percentile_ns(0.99)) * 1e-3;
  result.device_step_us_max = static_cast<double>(step_time.max_ns()) * 1e-3;
  const firmware::ControlTelemetry& final_telemetry = session.loop().telemetry();
  const double run_s = to_s(stopped_ns - kArmTimeNs);
  devices.finish(result, run_s);
  detail::record_controller_and_planner(result, lifecycle, session.loop().interaction_state(),
                                        final_telemetry, planner.pipeline().counters());
  result.simulated_s = run_s;

  devices.export_final_scene(options.export_scene_path);
  result.wall_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  return result;
}

}  // namespace sim
