// Doubles for a ControllerSession on real threads: a wrist that stays
// still, planner/online's real pipeline over scripted stages
// (tests/online/fake_stages), so a solution is certain to appear, and the
// session over them.
#pragma once

#include <array>
#include <memory>

#include "../online/fake_stages.hpp"
#include "doubles.hpp"
#include "drivers/linux/posix_clock.hpp"
#include "firmware/controller_planner.hpp"
#include "firmware/controller_session.hpp"
#include "firmware/lifecycle.hpp"
#include "firmware/log_ring.hpp"
#include "firmware/planner_service.hpp"
#include "firmware/ports/wrist_tracker.hpp"
#include "hal/clock.hpp"
#include "planner/online/online_planner.hpp"

namespace firmware_test {

// Reports the same wrist pose on every poll, stamped with the loop's clock.
class StillWristTracker final : public firmware::WristTracker {
 public:
  StillWristTracker(const hal::Clock& clock, const hal::WristSample& sample)
      : clock_(clock), sample_(sample) {}
  hal::Status poll(hal::WristSample& newest) noexcept override {
    newest = sample_;
    newest.time_ns = clock_.now_ns();
    ++counters_.samples;
    return hal::Status::ok;
  }
  firmware::TrackerCounters counters() const noexcept override { return counters_; }

 private:
  const hal::Clock& clock_;
  hal::WristSample sample_;
  firmware::TrackerCounters counters_{};
};

// planner/online's pipeline over scripted stages (tests/online/fake_stages):
// candidates within 20 mm of the wrist, every second one accepted.
class ScriptedPlanner final : public firmware::PlannerService {
 public:
  explicit ScriptedPlanner(const hal::Clock& clock)
      : clock_(clock),
        pipeline_(pipeline_config(), search_, testers_, clock_, wrist_, snapshots_,
                  planner::Pose::Identity()) {}
  firmware::HandPoseBox& hand_box() noexcept override { return wrist_; }
  firmware::SnapshotBox& snapshot_box() noexcept override { return snapshots_; }
  bool start(planner::online::Executor& executor) override { return pipeline_.start(executor); }
  void stop() noexcept override { pipeline_.stop(); }
  const planner::online::OnlinePlanner& pipeline() const { return pipeline_; }

 private:
  static planner::online::OnlinePlannerConfig pipeline_config() {
    planner::online::OnlinePlannerConfig config;
    config.slice_period_ns = 20'000'000;
    return config;
  }
  firmware::HalMonotonicClock clock_;
  firmware::HandPoseBox wrist_;
  firmware::SnapshotBox snapshots_;
  online_test::FakeSearch search_{7};
  online_test::FakeTester tester_{2, 20'000};
  std::array<planner::online::GraspTester*, 1> testers_{&tester_};
  planner::online::OnlinePlanner pipeline_;
};

inline hal::WristSample sample_at(double x_m, double y_m, double z_m) {
  hal::WristSample sample;
  sample.position_m = {x_m, y_m, z_m};
  return sample;
}

// A ControllerSession on the real clock over the doubles above: the Barrett
// test configuration, a wrist still at `wrist`, a 4-DOF fake actuator.
struct SessionOnDoubles {
  explicit SessionOnDoubles(const hal::WristSample& wrist)
      : tracker(clock, wrist),
        planner(clock),
        session(config, {actuator, tracker, commands, nullptr}, planner, clock, lifecycle, *log) {}

  firmware::ControllerConfig config = barrett_test_config();
  drivers::PosixClock clock;
  std::unique_ptr<firmware::LogRing> log = std::make_unique<firmware::LogRing>();
  firmware::Lifecycle lifecycle{*log};
  StillWristTracker tracker;
  FakeCommandInput commands;
  FakeHandActuator actuator{4};
  ScriptedPlanner planner;
  firmware::ControllerSession session;
};

}  // namespace firmware_test
