// A ControlLoop wired to the port doubles, stepped by hand at 500 Hz.
#pragma once

#include <gtest/gtest.h>

#include <memory>

#include "doubles.hpp"
#include "firmware/control_loop.hpp"

namespace firmware_test {

struct LoopRig {
  explicit LoopRig(const firmware::ControllerConfig& configuration = barrett_test_config())
      : config(configuration),
        loop(config,
             {actuator, tracker, commands, hand_box, snapshot_box, telemetry_box, lifecycle, *log,
              &observed_box, &posture},
             barrett_like_basis()) {
    lifecycle.configure(now_ns);
    lifecycle.arm(now_ns);
  }

  // One cycle, one period after the previous.
  void cycle() {
    now_ns += period_ns;
    loop.run_cycle(now_ns);
  }
  // One cycle with a fresh tracker sample (identity rotation) at position.
  void cycle_with_sample(double x_m, double y_m, double z_m) {
    tracker.deliver_at(x_m, y_m, z_m, now_ns + period_ns);
    cycle();
  }
  void publish_snapshot(std::initializer_list<planner::online::GraspSolution> solutions,
                        hal::TimeNs heartbeat_ns) {
    planner::online::SolutionSnapshot& snapshot = snapshot_box.writer_slot();
    snapshot = {};
    snapshot.sequence = ++sequence;
    snapshot.planner_heartbeat_ns = heartbeat_ns;
    for (const auto& solution : solutions) {
      snapshot.solutions[snapshot.solution_count++] = solution;
    }
    snapshot_box.publish();
  }

  // The newest published telemetry (a failure if none was published yet).
  const firmware::ControlTelemetry& telemetry() {
    static const firmware::ControlTelemetry kNone{};
    const firmware::ControlTelemetry* newest = telemetry_box.read();
    if (newest == nullptr) {
      ADD_FAILURE() << "no telemetry published yet";
      return kNone;
    }
    return *newest;
  }

  firmware::ControllerConfig config;
  hal::TimeNs now_ns = 1'000'000'000;
  hal::TimeNs period_ns = 2'000'000;
  std::uint64_t sequence = 0;
  FakeTracker tracker;
  FakeCommandInput commands;
  FakePostureChannel posture;  // read only with config.posture_channel.enabled
  FakeHandActuator actuator{4};
  firmware::HandPoseBox hand_box;
  firmware::SnapshotBox snapshot_box;
  firmware::TelemetryBox telemetry_box;
  firmware::SnapshotBox observed_box;  // the loop's copies of the snapshots it read
  std::unique_ptr<firmware::LogRing> log = std::make_unique<firmware::LogRing>();
  firmware::Lifecycle lifecycle{*log};
  firmware::ControlLoop loop;
};

}  // namespace firmware_test
