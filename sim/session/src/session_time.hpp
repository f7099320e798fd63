// How a handsim session's time moves: the one thing lockstep and realtime do
// differently. The runner loop (session_runner.cpp) is the same for both:
//   wait_for_world_turn()  the RT loop has run its cycle (lockstep: it is
//                          asleep until its next release; realtime: the
//                          next 1 ms device tick of wall time has come)
//   ... the user reacts, the planner works (lockstep) ...
//   step_devices()         the devices run up to the loop's next release
//                          (lockstep) or one tick (realtime)
//   ... faults, snapshot relay ...
//   release_loop()         lockstep: time moves to the release, the RT
//                          thread runs its cycle; realtime: nothing
// Lockstep keeps two simulated clocks: the devices' (moved in 1 ms ticks,
// also through the drivers' blocking bring-up) and the controller's, a
// threaded SimulatedClock on which the real PeriodicDriver sleeps; the
// controller's clock catches up only after the devices stepped, so both read
// the same time whenever the loop runs. Internal to sim_session.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "drivers/linux/posix_clock.hpp"
#include "firmware/duration_histogram.hpp"
#include "firmware/periodic_driver.hpp"
#include "firmware/thread_table.hpp"
#include "hal/clock.hpp"
#include "sim/device_stepping_clock.hpp"
#include "sim/session_result.hpp"
#include "sim/session_wall_clock.hpp"
#include "sim/simulated_clock.hpp"
#include "sim/stepped_device.hpp"

namespace sim::detail {

class SessionTime {
 public:
  virtual ~SessionTime() = default;
  virtual const char* mode() const noexcept = 0;
  // The controller's clock (RT loop, drivers' deadlines, planner heartbeat).
  virtual hal::Clock& rt_clock() noexcept = 0;
  // Sleeps on it step the devices (the drivers' blocking bring-up).
  virtual hal::Clock& bring_up_clock() noexcept = 0;
  virtual void add_device(SteppedDevice& device) = 0;
  // The session's time 0: the devices power up now (after the models and
  // the planner are loaded, which takes a load-dependent while).
  virtual void start_time_line() noexcept {}
  // How the RT thread measures its cycles.
  virtual firmware::CycleMeasurement measurement() noexcept = 0;
  // Before arming: the devices run until the arming time.
  virtual void run_devices_until(hal::TimeNs time_ns) = 0;
  // After arming (world thread set-up; failures go to the report).
  virtual void after_arm(const firmware::ThreadTable& threads, std::vector<std::string>& failures);
  // See the file comment. wait_for_world_turn() returns the time now.
  virtual hal::TimeNs wait_for_world_turn() noexcept = 0;
  virtual void step_devices() noexcept = 0;
  virtual void release_loop() noexcept {}
  // Lets a sleeping RT thread go for good (before the session stops it).
  virtual void stop_loop() noexcept {}
  // The world thread's own figures (realtime: device step lateness).
  virtual void finish(SessionResult& /*result*/) const {}
};

std::unique_ptr<SessionTime> make_lockstep_time();
std::unique_ptr<SessionTime> make_realtime_time();

}  // namespace sim::detail
