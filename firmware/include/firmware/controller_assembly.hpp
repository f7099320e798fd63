// The controller as one assembly, the same in handctl and handsim (DESIGN.md
// §3): from the parsed configuration and a device set it owns the on-line
// planner (ControllerPlanner), the hand bring-up and drivers (Barrett
// HandSetup, HandLink, BarrettHandActuator over any hal::CanBus, or a
// HandActuator of the caller's for hands without a CAN model), the Flock of
// Birds driver over any hal::SerialPort, the lifecycle and log ring, the
// ControllerSession (PeriodicDriver on the rt_loop thread) and one report.
// The binaries differ only in the devices handed in and the clocks.
// Control thread only.
#pragma once

#include <memory>
#include <optional>
#include <string>

#include "drivers/barrett/hand_link.hpp"
#include "drivers/flock/flock_tracker.hpp"
#include "firmware/barrett_hand_actuator.hpp"
#include "firmware/controller_config.hpp"
#include "firmware/controller_planner.hpp"
#include "firmware/controller_report.hpp"
#include "firmware/controller_session.hpp"
#include "firmware/flock_wrist_tracker.hpp"
#include "firmware/lifecycle.hpp"
#include "firmware/log_ring.hpp"
#include "firmware/periodic_driver.hpp"
#include "firmware/realtime_setup.hpp"
#include "hal/can_bus.hpp"
#include "hal/clock.hpp"
#include "hal/command_input.hpp"
#include "hal/posture_channel.hpp"
#include "hal/serial_port.hpp"

namespace firmware {

struct AssemblyOptions {
  SnapshotRouting routing = SnapshotRouting::direct;
  CycleMeasurement measurement;
};

// What the assembly drives. Exactly one of can and actuator.
struct AssemblyDevices {
  hal::CanBus* can = nullptr;        // the Barrett hand's bus
  HandActuator* actuator = nullptr;  // or a hand without a CAN model
  hal::SerialPort& tracker_port;
  hal::CommandInput& commands;
  hal::PostureChannelInput* posture_channel = nullptr;  // none: nullptr
};

class ControllerAssembly {
 public:
  // Loads the models and allocates the planner; nullptr with `error` naming
  // the key. rt_clock: what the RT loop, the drivers' deadlines and the
  // planner's heartbeats read; it and config must outlive the assembly.
  static std::unique_ptr<ControllerAssembly> create(const ControllerConfig& config,
                                                    hal::Clock& rt_clock,
                                                    const AssemblyOptions& options,
                                                    std::string& error);
  ~ControllerAssembly();
  ControllerAssembly(const ControllerAssembly&) = delete;
  ControllerAssembly& operator=(const ControllerAssembly&) = delete;

  // Configuration time, blocking: wakes and initialises the hand (HI) and
  // starts the tracker stream, sleeping on bring_up_clock (a simulator's
  // steps its devices). Then builds the session. False with `error` naming
  // the device and the problem. The devices must outlive the assembly.
  bool bring_up(const AssemblyDevices& devices, hal::Clock& bring_up_clock, std::string& error);

  // Starts the planner, arms, starts the RT thread (ControllerSession::arm).
  bool arm(bool best_effort, RtSetupReport& report);
  // RT thread, then planner threads; then leaves the Barrett motors idle.
  // Idempotent.
  void stop() noexcept;

  const ControllerConfig& config() const noexcept { return config_; }
  ControllerPlanner& planner() noexcept { return *planner_; }
  Lifecycle& lifecycle() noexcept { return lifecycle_; }
  LogRing& log() noexcept { return *log_; }
  // After bring_up().
  ControllerSession& session() noexcept { return *session_; }
  HandActuator& actuator() noexcept { return *actuator_; }

  // The controller's figures: as they were when stop() stopped the loop
  // (before the motors were idled), else as they are now (between lockstep
  // cycles, or from the RT thread's counters while it sleeps).
  ControllerReport report() const;

 private:
  ControllerAssembly(const ControllerConfig& config, hal::Clock& rt_clock,
                     const AssemblyOptions& options);
  bool bring_up_barrett(hal::CanBus& can, hal::Clock& bring_up_clock, std::string& error);
  ControllerReport live_report() const;

  const ControllerConfig& config_;
  hal::Clock& rt_clock_;
  AssemblyOptions options_;
  std::unique_ptr<LogRing> log_;
  Lifecycle lifecycle_;
  std::unique_ptr<ControllerPlanner> planner_;

  hal::CanBus* can_ = nullptr;
  std::unique_ptr<drivers::barrett::HandLink> link_;
  std::unique_ptr<BarrettHandActuator> barrett_;
  HandActuator* actuator_ = nullptr;
  std::unique_ptr<drivers::flock::FlockTracker> flock_;
  std::unique_ptr<FlockWristTracker> tracker_;
  std::unique_ptr<ControllerSession> session_;
  bool armed_ = false;
  std::optional<ControllerReport> at_stop_;
};

}  // namespace firmware
