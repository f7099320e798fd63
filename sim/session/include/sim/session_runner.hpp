// The simulation composition root behind `handsim run`: the controller
// configuration (handctl.yaml plus the scenario's overlay), the same
// firmware::ControllerAssembly handctl runs (planner, Barrett and Flock
// drivers, ControllerSession with the PeriodicDriver on the rt_loop thread)
// over the simulated devices (puck emulator on the virtual CAN bus with the
// hand/object physics, or simulated motors; Flock simulator on a serial
// pipe; scripted user and command input). One runner loop for both modes
// (session_time.hpp); they differ only in the clock.
//
// Lockstep (default): simulated time. The RT loop's PeriodicDriver sleeps on
// a threaded SimulatedClock that this thread moves only after the devices
// stepped (PX4's lockstep), so the loop and the world take turns; the
// planner runs in its deterministic mode on this thread, one slice of fixed
// work (planner.stage1_steps_per_slice annealing steps,
// planner.tests_per_slice closing checks) every planner.slice_s, so the
// result depends only on the scenario and the seed, never on machine load.
//
// Realtime (--realtime): see run_realtime_session.
#pragma once

#include <cstdint>
#include <functional>
#include <string>

#include "sim/scenario.hpp"
#include "sim/session_result.hpp"

namespace sim {

struct SessionOptions {
  Scenario scenario;
  // handctl's configuration file; empty: the source tree's
  // firmware/config/handctl.yaml, else /etc/handctl/handctl.yaml.
  std::string config_path;
  // A thread's own malloc count (handsim's interposed counter, or the tests'
  // test_support one), read on the RT thread; empty: allocations are not
  // measured (null in the report). Must itself not allocate.
  std::uint64_t (*thread_allocations)() noexcept = nullptr;
  std::string replay_path;        // JSON lines; empty: none
  std::string export_scene_path;  // OBJ of the final scene; empty: none
  std::string html_path;          // the HTML report (firmware/recording_report.hpp); empty: none
  // One line per simulated second on stderr-like output; null: quiet.
  std::function<void(const std::string&)> progress;
};

// Throws std::invalid_argument (with the file, key and problem) for a bad
// configuration, hand or object, std::runtime_error when the simulated
// devices cannot be brought up.
SessionResult run_lockstep_session(const SessionOptions& options);

// The same session on the real monotonic clock, in real time: the RT loop in
// firmware's ControllerSession (PeriodicDriver on its own thread, best effort:
// refused SCHED_FIFO or pinning is listed in rt_setup_failures, not fatal),
// the planner free-running on its own threads (stage 1, one tester), and the
// calling thread stepping the simulated devices and the user every 1 ms of
// wall time. Results vary from run to run (thread timing); the RT figures are
// real: wake-up latency, compute time and overruns on CLOCK_MONOTONIC.
// Allocations are counted on the RT thread when thread_allocations is set.
// Lift tests run after the loop stopped (in both modes). Throws as
// run_lockstep_session, and when the controller cannot arm.
SessionResult run_realtime_session(const SessionOptions& options);

}  // namespace sim
