// The minimum-jerk profile and moves of the human-like scripted user
// (sim/minimum_jerk.hpp).
#include "sim/minimum_jerk.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>

namespace {

TEST(MinimumJerkProfile, StartsAtZeroAndEndsAtOneWithZeroRateAndAcceleration) {
  EXPECT_DOUBLE_EQ(sim::minimum_jerk_progress(0.0), 0.0);
  EXPECT_DOUBLE_EQ(sim::minimum_jerk_progress(1.0), 1.0);
  EXPECT_DOUBLE_EQ(sim::minimum_jerk_rate(0.0), 0.0);
  EXPECT_DOUBLE_EQ(sim::minimum_jerk_rate(1.0), 0.0);
  EXPECT_DOUBLE_EQ(sim::minimum_jerk_acceleration(0.0), 0.0);
  EXPECT_DOUBLE_EQ(sim::minimum_jerk_acceleration(1.0), 0.0);
  EXPECT_DOUBLE_EQ(sim::minimum_jerk_progress(0.5), 0.5);  // symmetric: half way at half time
  EXPECT_DOUBLE_EQ(sim::minimum_jerk_rate(0.5), 1.875);    // the peak speed, 15/8 of the mean
}

TEST(MinimumJerkProfile, ProgressIsMonotoneAndItsRateIsItsDerivative) {
  constexpr int kSteps = 1000;
  double previous = sim::minimum_jerk_progress(0.0);
  for (int step = 1; step <= kSteps; ++step) {
    const double tau = static_cast<double>(step) / kSteps;
    const double progress = sim::minimum_jerk_progress(tau);
    EXPECT_GE(progress, previous) << "tau " << tau;
    EXPECT_GE(sim::minimum_jerk_rate(tau), 0.0) << "tau " << tau;
    const double h = 1e-6;
    if (tau + h <= 1.0 && tau - h >= 0.0) {
      const double numeric =
          (sim::minimum_jerk_progress(tau + h) - sim::minimum_jerk_progress(tau - h)) / (2 * h);
      EXPECT_NEAR(sim::minimum_jerk_rate(tau), numeric, 1e-6) << "tau " << tau;
    }
    previous = progress;
  }
}

TEST(MinimumJerkProfile, HoldsItsEndsOutsideTheUnitInterval) {
  EXPECT_DOUBLE_EQ(sim::minimum_jerk_progress(-0.5), 0.0);
  EXPECT_DOUBLE_EQ(sim::minimum_jerk_progress(1.5), 1.0);
  EXPECT_DOUBLE_EQ(sim::minimum_jerk_rate(1.5), 0.0);
}

TEST(MinimumJerkAxis, FromAMovingStartMeetsAllSixBoundaryConditions) {
  const double x0 = 0.1, v0 = -0.4, a0 = 2.0, x1 = 0.35, T = 0.8;
  const sim::MinimumJerkAxis axis(x0, v0, a0, x1, T);
  EXPECT_NEAR(axis.position(0.0), x0, 1e-12);
  EXPECT_NEAR(axis.velocity(0.0), v0, 1e-12);
  EXPECT_NEAR(axis.acceleration(0.0), a0, 1e-12);
  EXPECT_NEAR(axis.position(T), x1, 1e-12);
  EXPECT_NEAR(axis.velocity(T - 1e-12), 0.0, 1e-9);
  EXPECT_NEAR(axis.acceleration(T - 1e-12), 0.0, 1e-9);
  EXPECT_DOUBLE_EQ(axis.position(T + 1.0), x1);  // at rest after its end
  EXPECT_DOUBLE_EQ(axis.velocity(T + 1.0), 0.0);
}

TEST(MinimumJerkAxis, FromRestIsTheRestToRestProfileScaled) {
  const sim::MinimumJerkAxis axis(1.0, 0.0, 0.0, 3.0, 2.0);
  for (double t = 0.0; t <= 2.0; t += 0.1) {
    EXPECT_NEAR(axis.position(t), 1.0 + 2.0 * sim::minimum_jerk_progress(t / 2.0), 1e-12);
    EXPECT_NEAR(axis.velocity(t), 2.0 * sim::minimum_jerk_rate(t / 2.0) / 2.0, 1e-12);
  }
}

TEST(MinimumJerkPoseMove, EndsExactlyAtItsTargetAtRestWithItsBendGone) {
  sim::PoseMotion start;
  start.X.translation() = planner::Vector3(0.3, 0.0, 0.2);
  start.velocity_m_per_s = planner::Vector3(0.0, 0.1, 0.0);
  planner::Pose target = planner::Pose::Identity();
  target.translation() = planner::Vector3(0.05, 0.02, 0.15);
  target.linear() =
      Eigen::AngleAxisd(1.2, planner::Vector3(0, 1, 1).normalized()).toRotationMatrix();
  const planner::Vector3 bend(0.0, 0.0, 0.02);
  const sim::MinimumJerkPoseMove move(start, target, 0.9, bend);

  const sim::PoseMotion begin = move.at(0.0);
  EXPECT_LT((begin.X.translation() - start.X.translation()).norm(), 1e-12);
  EXPECT_LT((begin.velocity_m_per_s - start.velocity_m_per_s).norm(), 1e-12);
  EXPECT_LT(Eigen::AngleAxisd(begin.X.linear().transpose() * start.X.linear()).angle(), 1e-9);

  const sim::PoseMotion almost = move.at(0.9 - 1e-9);
  EXPECT_LT((almost.X.translation() - target.translation()).norm(), 1e-7);
  EXPECT_LT(Eigen::AngleAxisd(almost.X.linear().transpose() * target.linear()).angle(), 1e-6);
  EXPECT_LT(almost.velocity_m_per_s.norm(), 1e-6);
  EXPECT_LT(almost.angular_rate_rad_per_s.norm(), 1e-6);

  // Half way the path is bent by the full offset (4 s (1 - s) = 1 at s = 1/2)
  // from where the unbent move would be.
  const sim::MinimumJerkPoseMove straight(start, target, 0.9);
  EXPECT_LT(((move.at(0.45).X.translation() - straight.at(0.45).X.translation()) - bend).norm(),
            1e-12);
}

}  // namespace
