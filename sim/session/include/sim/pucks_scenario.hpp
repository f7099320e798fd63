// handsim-pucks --scenario: a handsim scenario's scripted user in the
// emulator process of the HIL test. The user's wrist drives the tracker
// simulator, the object physics of handsim stops the emulated pucks' fingers
// on the object, the user watches handctl through its log lines
// (ControllerLogView) and the emulated fingers, and presses its keys through
// whatever the caller wires to poll_command() (a uinput button). After the
// run, the lift test of the grasp the user lifted says whether it held.
// One thread (the emulator's loop), inside a planner::models::OdeThreadScope.
#pragma once

#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <string_view>

#include "firmware/controller_config.hpp"
#include "hal/clock.hpp"
#include "hal/command_input.hpp"
#include "sim/barrett_hand_emulator.hpp"
#include "sim/flock_tracker_simulator.hpp"
#include "sim/scenario.hpp"

namespace sim {

class PucksScenario {
 public:
  // Loads the configuration's hand and object models. Throws
  // std::runtime_error naming the scenario or key when they do not fit (the
  // hand must be the Barrett, the scenario's hand and object those of the
  // configuration handctl runs with).
  PucksScenario(const Scenario& scenario, const firmware::ControllerConfig& config,
                const hal::Clock& clock);
  ~PucksScenario();
  PucksScenario(const PucksScenario&) = delete;
  PucksScenario& operator=(const PucksScenario&) = delete;

  WristTrajectory& wrist() noexcept;
  FingerContactHook& contact_hook() noexcept;

  // One line of handctl's output.
  void read_controller_line(std::string_view line);
  // Before the emulator steps: the hand where the user holds it.
  void before_step(const BarrettHandEmulator& hand) noexcept;
  // After it stepped: the user looks and acts (at the controller's rate).
  void after_step(hal::TimeNs now_ns, const BarrettHandEmulator& hand);
  // A command the user gave that is due now, if any.
  std::optional<hal::UserCommand> poll_command() noexcept;

  bool lifted() const noexcept;
  bool user_done() const noexcept;
  // After the run: the lift test of the lifted grasp and what happened, for
  // the report (times on CLOCK_MONOTONIC and, for the CAN log, the Unix clock).
  nlohmann::json finish();

 private:
  struct State;
  std::unique_ptr<State> state_;
};

}  // namespace sim
