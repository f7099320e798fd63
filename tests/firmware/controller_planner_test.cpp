// The real on-line planner as the controller builds it from its
// configuration: key-naming errors for a bad hand or object, and a short
// threaded run behind the RT loop (ControllerSession over port doubles) in
// which the planner's snapshots reach the loop and the search runs. Whether
// it finds a grasp in that time is the planner's business (issue 6), so
// solutions are reported, not asserted, here. Also the DOF-order check of
// bring-up: the configuration against the hand model and the actuator.
#include "firmware/controller_planner.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <span>
#include <string>
#include <thread>
#include <utility>

#include "doubles.hpp"
#include "drivers/linux/posix_clock.hpp"
#include "firmware/controller_assembly.hpp"
#include "firmware/controller_session.hpp"
#include "hal/serial_port.hpp"

namespace {

using namespace std::chrono_literals;

firmware::ControllerConfig planner_config(const char* hand, const char* object) {
  firmware::ControllerConfig config = firmware_test::barrett_test_config();
  config.hand_model = hand;
  config.object_mesh = object;
  return config;
}

TEST(ControllerPlanner, UnknownHandNamesTheKey) {
  drivers::PosixClock clock;
  std::string error;
  EXPECT_EQ(firmware::ControllerPlanner::build(planner_config("octopus", "sphere"), clock, error),
            nullptr);
  EXPECT_NE(error.find("key 'hand.model'"), std::string::npos) << error;
  EXPECT_NE(error.find("octopus"), std::string::npos) << error;
}

TEST(ControllerPlanner, ModelsDirWithoutHandsNamesTheKeyAndTheFolder) {
  drivers::PosixClock clock;
  std::string error;
  firmware::ControllerConfig config = planner_config("barrett", "sphere");
  config.models_dir = "/nonexistent/handctl/models";
  EXPECT_EQ(firmware::ControllerPlanner::build(config, clock, error), nullptr);
  EXPECT_NE(error.find("key 'hand.models_dir'"), std::string::npos) << error;
  EXPECT_NE(error.find("/nonexistent/handctl/models"), std::string::npos) << error;
}

TEST(ControllerPlanner, DofCountMismatchNamesTheKey) {
  drivers::PosixClock clock;
  std::string error;
  firmware::ControllerConfig config = planner_config("barrett", "sphere");
  config.dofs.pop_back();
  EXPECT_EQ(firmware::ControllerPlanner::build(config, clock, error), nullptr);
  EXPECT_NE(error.find("key 'hand.dofs'"), std::string::npos) << error;
}

TEST(ControllerPlanner, SwappedDofOrderNamesBothOrders) {
  drivers::PosixClock clock;
  std::string error;
  firmware::ControllerConfig config = planner_config("barrett", "sphere");
  std::swap(config.dofs[1], config.dofs[2]);  // same count, f2 before f1
  EXPECT_EQ(firmware::ControllerPlanner::build(config, clock, error), nullptr);
  EXPECT_NE(error.find("key 'hand.dofs'"), std::string::npos) << error;
  EXPECT_NE(error.find("the configuration lists [spread, f2, f1, f3]"), std::string::npos) << error;
  EXPECT_NE(error.find("the hand model 'barrett' has [spread, f1, f2, f3]"), std::string::npos)
      << error;
}

// A tracker port that never answers: bring-up must fail before it is used.
class SilentSerialPort final : public hal::SerialPort {
 public:
  hal::Status configure(const hal::SerialConfig&) noexcept override { return hal::Status::ok; }
  hal::Status read(std::span<std::uint8_t>, std::size_t& bytes_read) noexcept override {
    bytes_read = 0;
    return hal::Status::would_block;
  }
  hal::Status write(std::span<const std::uint8_t>, std::size_t& written) noexcept override {
    written = 0;
    return hal::Status::would_block;
  }
  hal::Status flush() noexcept override { return hal::Status::ok; }
  hal::Status set_modem_lines(bool, bool) noexcept override { return hal::Status::ok; }
};

TEST(ControllerAssembly, ActuatorWithAnotherDofOrderFailsBringUpNamingBothOrders) {
  drivers::PosixClock clock;
  std::string error;
  const firmware::ControllerConfig config = planner_config("barrett", "sphere");
  auto assembly = firmware::ControllerAssembly::create(config, clock, {}, error);
  ASSERT_NE(assembly, nullptr) << error;
  firmware_test::FakeHandActuator actuator(4);
  actuator.dof_names = {"spread", "f1", "f3", "f2"};
  SilentSerialPort tracker_port;
  firmware_test::FakeCommandInput commands;
  EXPECT_FALSE(
      assembly->bring_up({nullptr, &actuator, tracker_port, commands, nullptr}, clock, error));
  EXPECT_NE(error.find("key 'hand.dofs': the configuration lists [spread, f1, f2, f3], the "
                       "hand's actuator has [spread, f1, f3, f2]"),
            std::string::npos)
      << error;
}

TEST(ControllerPlanner, UnreadableMeshNamesTheKey) {
  drivers::PosixClock clock;
  std::string error;
  EXPECT_EQ(firmware::ControllerPlanner::build(planner_config("barrett", "/nonexistent/object.stl"),
                                               clock, error),
            nullptr);
  EXPECT_NE(error.find("key 'object.mesh'"), std::string::npos) << error;
}

// Reports a wrist 15 cm from the origin along +x, approach (+z of the hand)
// pointing back at the object.
class StandoffTracker final : public firmware::WristTracker {
 public:
  explicit StandoffTracker(const hal::Clock& clock) : clock_(clock) {}
  hal::Status poll(hal::WristSample& newest) noexcept override {
    newest = {};
    newest.time_ns = clock_.now_ns();
    newest.position_m = {0.15, 0.0, 0.0};
    newest.rotation = {0, 0, -1, 0, 1, 0, 1, 0, 0};
    ++counters_.samples;
    return hal::Status::ok;
  }
  firmware::TrackerCounters counters() const noexcept override { return counters_; }

 private:
  const hal::Clock& clock_;
  firmware::TrackerCounters counters_{};
};

TEST(ControllerPlanner, RealPlannerThreadsServeTheLoopAndStopCleanly) {
  drivers::PosixClock clock;
  std::string error;
  const firmware::ControllerConfig config = planner_config("barrett", "sphere");
  auto planner = firmware::ControllerPlanner::build(config, clock, error);
  ASSERT_NE(planner, nullptr) << error;
  auto log = std::make_unique<firmware::LogRing>();
  firmware::Lifecycle lifecycle(*log);
  StandoffTracker tracker(clock);
  firmware_test::FakeCommandInput commands;
  firmware_test::FakeHandActuator actuator(4);
  firmware::ControllerSession session(config, {actuator, tracker, commands, nullptr}, *planner,
                                      clock, lifecycle, *log);
  firmware::RtSetupReport report;
  ASSERT_TRUE(session.arm(/*best_effort=*/true, report));
  EXPECT_TRUE(planner->running());
  std::this_thread::sleep_for(2s);
  const auto stop_started = std::chrono::steady_clock::now();
  session.stop();
  const auto stop_time = std::chrono::steady_clock::now() - stop_started;

  const firmware::ControlTelemetry& telemetry = session.loop().telemetry();
  const firmware::PlannerCounters counters = planner->counters();
  std::printf("real planner, 2 s: %llu evaluations, %llu closings, %llu accepted, loop saw %u\n",
              static_cast<unsigned long long>(counters.stage1_evaluations),
              static_cast<unsigned long long>(counters.pipeline.stage2_closings),
              static_cast<unsigned long long>(counters.pipeline.stage2_accepted),
              telemetry.solution_count);
  EXPECT_TRUE(telemetry.planner_seen) << "no planner snapshot reached the loop";
  EXPECT_FALSE(telemetry.planner_stalled);
  EXPECT_GE(counters.pipeline.retargets, 1U) << "the wrist pose did not reach the planner";
  EXPECT_GT(counters.stage1_evaluations, 0U);
  EXPECT_GT(counters.pipeline.snapshots_published, 0U);
  EXPECT_FALSE(planner->running());
  EXPECT_LT(stop_time, 5s);
  EXPECT_EQ(lifecycle.state(), firmware::LifecycleState::armed);
}

}  // namespace
