// X_WristHand on one side of the box only: the RT loop publishes the hand
// pose, and the on-line planner (its pipeline over fake stages) takes it as
// its search target unchanged. A non-identity mounting must give the planner
// the target it computed when the box carried the wrist pose and the
// planner applied X_WristHand itself.
#include <gtest/gtest.h>

#include <array>
#include <memory>

#include "../online/fake_stages.hpp"
#include "loop_rig.hpp"
#include "planner/online/online_planner.hpp"

namespace {

TEST(HandPoseToPlanner, NonIdentityWristHandGivesThePlannerTheSameTargetAsBefore) {
  firmware::ControllerConfig config = firmware_test::barrett_test_config();
  config.mounting.X_WorldObject.translation() = planner::Vector3(0.5, 0, 0);
  config.mounting.X_SensorWrist.translation() = planner::Vector3(0, 0, 0.1);
  config.mounting.X_WristHand.rotate(Eigen::AngleAxisd(0.4, planner::Vector3::UnitX()));
  config.mounting.X_WristHand.translation() = planner::Vector3(0.01, 0.02, 0.08);
  auto rig = std::make_unique<firmware_test::LoopRig>(config);

  online_test::FakeSearch search(1);
  online_test::FakeTester tester;
  std::array<planner::online::GraspTester*, 1> testers{&tester};
  online_test::ManualClock clock;
  planner::LatestValueBox<planner::online::SolutionSnapshot> snapshots;
  planner::online::OnlinePlanner pipeline({}, search, testers, clock, rig->hand_box, snapshots,
                                          planner::Pose::Identity());
  rig->cycle_with_sample(0.2, -0.1, 0.05);
  pipeline.run_deterministic_slice();

  hal::WristSample sample;
  sample.position_m = {0.2, -0.1, 0.05};
  const planner::Pose X_ObjectWrist =
      config.mounting.X_WorldObject.inverse() * config.mounting.X_WorldTracker *
      firmware::tracker_sensor_pose(sample) * config.mounting.X_SensorWrist;
  // Before: the wrist pose went through the box, the planner multiplied.
  const planner::Pose target_before =
      planner::from_row_major(planner::to_row_major(X_ObjectWrist)) * config.mounting.X_WristHand;
  EXPECT_EQ(pipeline.counters().retargets, 1U);
  EXPECT_TRUE(search.target().isApprox(target_before, 1e-12));
  EXPECT_FALSE(search.target().isApprox(X_ObjectWrist, 1e-3));  // the mounting does count
}

}  // namespace
