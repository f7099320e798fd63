// The scripted user's side of handsim-pucks --scenario; see the header.
#include "sim/pucks_scenario.hpp"

#include <ctime>
#include <stdexcept>
#include <string>
#include <vector>

#include "planner/closing/lift_test.hpp"
#include "planner/models/hand_loader.hpp"
#include "planner/models/object_set.hpp"
#include "session_parts.hpp"
#include "sim/controller_log_view.hpp"
#include "sim/hand_object_physics.hpp"
#include "sim/scripted_command_input.hpp"
#include "sim/scripted_user.hpp"

namespace sim {

namespace {

// A moment of the run on both clocks: CLOCK_MONOTONIC (handctl's log lines)
// and the Unix clock (candump -L stamps).
struct Moment {
  double monotonic_s = 0.0;
  double unix_s = 0.0;
};

Moment moment_at(hal::TimeNs monotonic_ns) {
  timespec now{};
  ::clock_gettime(CLOCK_REALTIME, &now);
  return {hal::ns_to_seconds(monotonic_ns),
          static_cast<double>(now.tv_sec) + static_cast<double>(now.tv_nsec) * 1e-9};
}

nlohmann::json to_json(const std::optional<Moment>& moment) {
  if (!moment) {
    return nullptr;
  }
  return {{"monotonic_s", moment->monotonic_s}, {"unix_s", moment->unix_s}};
}

void check_fits(const Scenario& scenario, const firmware::ControllerConfig& config) {
  auto fail = [&](const std::string& problem) {
    throw std::runtime_error("scenario '" + scenario.name + "' (" + scenario.source +
                             "): " + problem);
  };
  if (!scenario.hand.empty() && scenario.hand != config.hand_model) {
    fail("hand '" + scenario.hand + "' is not the configuration's hand.model '" +
         config.hand_model + "' (handctl runs with the configuration)");
  }
  if (!scenario.object.empty() && scenario.object != config.object_mesh) {
    fail("object '" + scenario.object + "' is not the configuration's object.mesh '" +
         config.object_mesh + "' (handctl runs with the configuration)");
  }
  if (!scenario.controller_overlay_text.empty()) {
    fail("a controller: overlay cannot reach handctl; change its configuration file instead");
  }
  const CanFaults& can = scenario.can;
  const bool can_faults = can.puck_silent_at_s || can.bus_off_at_s || can.puck_late_at_s ||
                          can.error_passive_at_s || can.error_burst_at_s || can.foreign_frames_at_s;
  const TrackerFaults& tracker = scenario.tracker;
  const bool tracker_faults =
      !tracker.silences_s.empty() || !tracker.garbage_s.empty() || !tracker.wrong_baud_s.empty();
  const bool planner_faults = scenario.planner.corrupt_at_s || scenario.planner.stall_at_s;
  if (can_faults || tracker_faults || planner_faults || scenario.user.cycles != 1 ||
      !scenario.user.recovery_gestures_at_s.empty()) {
    fail(
        "faults, recovery gestures and soak cycles are not run by handsim-pucks "
        "(its --silent-after and SIGUSR1 silence a puck)");
  }
}

std::vector<double> to_vector(const std::array<double, 4>& values) {
  return {values.begin(), values.end()};
}

}  // namespace

struct PucksScenario::State {
  State(const Scenario& scenario_in, const firmware::ControllerConfig& config,
        const hal::Clock& clock)
      : scenario(scenario_in),
        hand(planner::models::load_hand(
            config.hand_model, planner::models::PackagePath::default_path(config.models_dir))),
        object(planner::models::load_object_by_name_or_path(config.object_mesh,
                                                            config.planner.object_scale)),
        physics(hand, object),
        commands(clock),
        view(static_cast<std::uint32_t>(hand.dof_count())),
        world(make_world(config)),
        user(scenario.user, detail::approach_directions(scenario), world, commands),
        period_ns(hal::seconds_to_ns(1.0 / config.rate_hz)) {}

  UserWorld make_world(const firmware::ControllerConfig& config) const {
    // Where handctl believes the object and the transmitter are: the user
    // must move in the world the controller plans in.
    UserWorld made;
    made.X_WorldObject = config.mounting.X_WorldObject;
    made.X_WorldTracker = config.mounting.X_WorldTracker;
    made.X_SensorWrist = config.mounting.X_SensorWrist;
    made.X_WristHand = config.mounting.X_WristHand;
    made.center_Object = object.mass.center_of_mass_m;
    made.R_HandApproach = hand.X_HandApproach().linear();
    return made;
  }

  Scenario scenario;
  planner::models::HandModel hand;
  planner::models::ObjectModel object;
  HandObjectPhysics physics;
  ScriptedCommandInput commands;
  ControllerLogView view;
  UserWorld world;
  ScriptedUser user;
  hal::TimeNs period_ns;
  hal::TimeNs next_update_ns = -1;

  std::optional<Moment> armed_at;
  std::optional<Moment> first_preshape_at;
  std::optional<Moment> first_close_at;
  std::optional<Moment> holding_at;
  std::optional<Moment> lifted_at;
  std::uint32_t close_presses = 0;
  std::optional<planner::online::GraspSolution> shown_at_close;
  planner::Pose grasp_X_ObjectHand = planner::Pose::Identity();
  BarrettPosture posture_at_lift{};
  bool holding_at_lift = false;
};

PucksScenario::PucksScenario(const Scenario& scenario, const firmware::ControllerConfig& config,
                             const hal::Clock& clock) {
  check_fits(scenario, config);
  try {
    state_ = std::make_unique<State>(scenario, config, clock);
  } catch (const std::exception& problem) {
    throw std::runtime_error("hand '" + config.hand_model + "' and object '" + config.object_mesh +
                             "': " + problem.what());
  }
}

PucksScenario::~PucksScenario() = default;

WristTrajectory& PucksScenario::wrist() noexcept {
  return state_->user;
}

FingerContactHook& PucksScenario::contact_hook() noexcept {
  return state_->physics;
}

void PucksScenario::read_controller_line(std::string_view line) {
  state_->view.read_line(line);
}

void PucksScenario::before_step(const BarrettHandEmulator& hand) noexcept {
  state_->physics.set_hand_pose(state_->user.X_ObjectHand());
  state_->physics.set_spread_rad(hand.spread_angle_rad());
}

void PucksScenario::after_step(hal::TimeNs now_ns, const BarrettHandEmulator& hand) {
  State& s = *state_;
  // A person waits for the hand to be ready before reaching for the object.
  if (!s.view.ever_armed()) {
    return;
  }
  if (!s.armed_at) {
    s.armed_at = moment_at(now_ns);
    s.next_update_ns = now_ns;
  }
  if (now_ns < s.next_update_ns) {
    return;
  }
  s.next_update_ns += s.period_ns;
  if (s.next_update_ns <= now_ns) {
    s.next_update_ns = now_ns + s.period_ns;  // after a long preemption
  }
  const BarrettPosture posture = barrett_posture(hand);
  UserView view;
  view.state = s.view.state();
  view.selected = s.view.selected();
  view.hand_dofs_rad = posture.dofs_rad;
  if (!s.first_preshape_at && view.state == firmware::InteractionState::preshape) {
    s.first_preshape_at = moment_at(now_ns);
  }
  if (!s.holding_at && view.state == firmware::InteractionState::holding) {
    s.holding_at = moment_at(now_ns);
  }
  const UserEvents events = s.user.update(now_ns, view);
  if (events.close_pressed) {
    ++s.close_presses;
    if (!s.first_close_at) {
      s.first_close_at = moment_at(now_ns);
      s.grasp_X_ObjectHand = s.user.grasp_X_ObjectHand();
      if (const planner::online::GraspSolution* shown = s.user.shown_grasp()) {
        s.shown_at_close = *shown;
      }
    }
  }
  if (events.lift_done && !s.lifted_at) {
    s.lifted_at = moment_at(now_ns);
    s.posture_at_lift = posture;
    s.holding_at_lift = view.state == firmware::InteractionState::holding && s.view.armed();
  }
}

std::optional<hal::UserCommand> PucksScenario::poll_command() noexcept {
  hal::CommandEvent event{};
  if (state_->commands.poll(event) == hal::Status::ok) {
    return event.command;
  }
  return std::nullopt;
}

bool PucksScenario::lifted() const noexcept {
  return state_->lifted_at.has_value();
}

bool PucksScenario::user_done() const noexcept {
  return state_->user.phase() == UserPhase::done;
}

nlohmann::json PucksScenario::finish() {
  State& s = *state_;
  nlohmann::json report;
  report["scenario"] = s.scenario.name;
  report["controller_armed_at"] = to_json(s.armed_at);
  report["first_preshape_at"] = to_json(s.first_preshape_at);
  report["first_close_at"] = to_json(s.first_close_at);
  report["close_presses"] = s.close_presses;
  report["holding_at"] = to_json(s.holding_at);
  report["lifted_at"] = to_json(s.lifted_at);
  report["user_phase"] = to_string(s.user.phase());
  report["user_gave_up"] = s.user.gave_up();
  report["approaches_tried"] = s.user.approaches_tried();
  report["malformed_log_records"] = s.view.malformed_records();
  report["grasp_held"] = false;
  report["lift_test"] = nullptr;
  if (s.shown_at_close) {
    const planner::Pose planned = planner::from_row_major(s.shown_at_close->X_ObjectHand);
    report["closed_on_solution"] = s.shown_at_close->solution_id;
    report["grasp_position_error_m"] =
        (planned.translation() - s.grasp_X_ObjectHand.translation()).norm();
  }
  if (!s.lifted_at) {
    return report;
  }
  // The grasp as the emulator's physics left it: the wrist where the user
  // pressed close, the fingers where the pucks stopped on the object.
  planner::closing::LiftTest lift_test(s.hand, s.object, planner::closing::LiftTestConfig{});
  const std::vector<double> dofs = to_vector(s.posture_at_lift.dofs_rad);
  const std::vector<double> breakaway = to_vector(s.posture_at_lift.breakaway_at_rad);
  const planner::closing::LiftTestResult lift =
      lift_test.run(s.grasp_X_ObjectHand, dofs, breakaway);
  report["controller_holding_at_lift"] = s.holding_at_lift;
  report["posture_at_lift_rad"] = dofs;
  report["lift_test"] = {{"held", lift.held},
                         {"max_displacement_m", lift.max_displacement_m},
                         {"max_rotation_rad", lift.max_rotation_rad},
                         {"initial_penetration_m", lift.initial_penetration_m},
                         {"directions_run", lift.directions_run}};
  report["grasp_held"] = s.holding_at_lift && lift.held;
  return report;
}

}  // namespace sim
