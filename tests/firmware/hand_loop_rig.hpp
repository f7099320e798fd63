// The RT loop over the Barrett adapter (HandLink on the virtual CAN bus) and
// the emulated hand, 500 Hz loop, 1 ms device steps, in lockstep: the
// controller without the planner, which tests feed snapshots by hand.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "doubles.hpp"
#include "drivers/barrett/hand_link.hpp"
#include "drivers/barrett/hand_setup.hpp"
#include "firmware/barrett_hand_actuator.hpp"
#include "firmware/control_loop.hpp"
#include "sim/barrett_hand_emulator.hpp"
#include "sim/device_stepping_clock.hpp"
#include "sim/simulated_clock.hpp"
#include "sim/virtual_can_bus.hpp"

namespace firmware_test {

namespace barrett = drivers::barrett;

inline constexpr hal::TimeNs kPeriodNs = 2'000'000;

struct HandLoopRig {
  HandLoopRig() : emulator(bus.endpoint(1), sim::BarrettEmulatorConfig{}) {
    clock.add_device(emulator);
    barrett::HandSetup setup(bus.endpoint(0), clock);
    std::vector<barrett::NodeInfo> found;
    std::string problem;
    brought_up = setup.bring_up(found, problem) == hal::Status::ok &&
                 setup.initialise_hand() == hal::Status::ok;
    table = setup.hand_table();
    link = std::make_unique<barrett::HandLink>(bus.endpoint(0), clock, table,
                                               barrett::HandLinkConfig{});
    actuator =
        std::make_unique<firmware::BarrettHandActuator>(*link, firmware::BarrettActuatorConfig{});
    loop = std::make_unique<firmware::ControlLoop>(
        config, firmware::ControlLoopPorts{*actuator, tracker, commands, hand_box, snapshot_box,
                                           telemetry_box, lifecycle, *log, nullptr, nullptr});
    lifecycle.configure(clock.now_ns());
    lifecycle.arm(clock.now_ns());
  }

  void cycle(double wrist_z_m) {
    clock.sleep_until_ns(clock.now_ns() + kPeriodNs);
    tracker.deliver_at(0, 0, wrist_z_m, clock.now_ns());
    loop->run_cycle(clock.now_ns());
  }
  void publish(const planner::online::GraspSolution& solution) {
    auto& snapshot = snapshot_box.writer_slot();
    snapshot = {};
    snapshot.planner_heartbeat_ns = clock.now_ns();
    snapshot.solutions[0] = solution;
    snapshot.solution_count = 1;
    snapshot_box.publish();
  }
  std::int32_t puck_mode(std::size_t puck) const {
    return emulator.property(puck, *table.id(barrett::Property::mode));
  }

  firmware::ControllerConfig config = barrett_test_config();
  sim::SimulatedClock time;
  sim::DeviceSteppingClock clock{time};
  // Endpoint 2 is free for a bus analyser.
  sim::VirtualCanBus bus{3};
  sim::BarrettHandEmulator emulator;
  bool brought_up = false;
  barrett::PropertyTable table;
  std::unique_ptr<barrett::HandLink> link;
  std::unique_ptr<firmware::BarrettHandActuator> actuator;
  FakeTracker tracker;
  FakeCommandInput commands;
  firmware::HandPoseBox hand_box;
  firmware::SnapshotBox snapshot_box;
  firmware::TelemetryBox telemetry_box;
  std::unique_ptr<firmware::LogRing> log = std::make_unique<firmware::LogRing>();
  firmware::Lifecycle lifecycle{*log};
  std::unique_ptr<firmware::ControlLoop> loop;
};

}  // namespace firmware_test
