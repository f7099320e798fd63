// The simulation composition root behind `handsim run`: wires the real
// firmware (ControlLoop, interaction state machine, safety envelope,
// BarrettHandActuator over the real Barrett driver, FlockWristTracker over
// the real Flock driver) and the real on-line planner to the simulated
// devices (puck emulator on the virtual CAN bus with the hand/object physics,
// Flock simulator on a serial pipe, scripted user and command input), runs
// the scenario and measures it.
//
// Lockstep (default): one thread; simulated time; the planner runs in its
// deterministic single-thread mode, one slice of fixed work
// (planner.stage1_steps_per_slice annealing steps, planner.tests_per_slice
// closing checks) every planner.slice_s of simulated time, so the result
// depends only on the scenario and the seed, never on machine load.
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
  // The calling thread's malloc count (handsim's interposed counter, or the
  // tests' test_support one); empty: allocations are not measured (null in
  // the report). Must itself not allocate.
  std::uint64_t (*thread_allocations)() noexcept = nullptr;
  std::string replay_path;        // JSON lines; empty: none
  std::string export_scene_path;  // OBJ of the final scene; empty: none
  // One line per simulated second on stderr-like output; null: quiet.
  std::function<void(const std::string&)> progress;
};

// Throws std::runtime_error (with the file and problem) when the hand or
// object cannot be loaded or the simulated hand cannot be brought up.
SessionResult run_lockstep_session(const SessionOptions& options);

// The same session on the real monotonic clock, in real time: the RT loop in
// firmware's ControllerSession (PeriodicDriver on its own thread, best effort:
// refused SCHED_FIFO or pinning is listed in rt_setup_failures, not fatal),
// the planner free-running on its own threads (stage 1, one tester), and the
// calling thread stepping the simulated devices and the user every 1 ms of
// wall time. Results vary from run to run (thread timing); the RT figures are
// real: wake-up latency, compute time and overruns on CLOCK_MONOTONIC.
// Allocations are counted on the RT thread when thread_allocations is set.
// Lift tests run after the loop stopped. Throws as run_lockstep_session, and
// when the controller cannot arm.
SessionResult run_realtime_session(const SessionOptions& options);

}  // namespace sim
