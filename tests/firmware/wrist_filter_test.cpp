// The wrist filter: no lag on clean input, the noise estimated on line and
// reduced, dropouts predicted across, long gaps restarted, no allocation.
// Each stream is 100 Hz, the Flock's record rate.
#include "firmware/wrist_filter.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <random>
#include <vector>

#include "test_support/allocation_counter.hpp"

namespace {

using firmware::WristEstimate;
using firmware::WristFilter;
using planner::Matrix3;
using planner::Pose;
using planner::Vector3;

constexpr std::int64_t kSampleNs = 10'000'000;
constexpr double kSample_s = 0.01;

double angle_between(const Matrix3& a, const Matrix3& b) {
  return Eigen::AngleAxisd(a.transpose() * b).angle();
}

Pose pose_at(const Vector3& p, const Matrix3& R = Matrix3::Identity()) {
  Pose X = Pose::Identity();
  X.translation() = p;
  X.linear() = R;
  return X;
}

// A minimum-jerk reach of distance_m along x in duration_s (a person's reach).
double minimum_jerk(double distance_m, double duration_s, double t_s) {
  const double tau = std::clamp(t_s / duration_s, 0.0, 1.0);
  return distance_m * (10.0 * std::pow(tau, 3) - 15.0 * std::pow(tau, 4) + 6.0 * std::pow(tau, 5));
}

TEST(WristFilter, FollowsACleanConstantVelocityWithoutLag) {
  WristFilter filter;
  double max_error_m = 0.0;
  double max_error_rad = 0.0;
  for (int k = 0; k < 300; ++k) {
    const double t_s = k * kSample_s;
    const Matrix3 R = Eigen::AngleAxisd(1.0 * t_s, Vector3::UnitZ()).toRotationMatrix();
    const Pose truth = pose_at(Vector3(0.5 * t_s, -0.2 * t_s, 0.1), R);
    const WristEstimate estimate = filter.update(truth, k * kSampleNs);
    if (k >= 10) {
      max_error_m =
          std::max(max_error_m, (estimate.X_ObjectHand.translation() - truth.translation()).norm());
      max_error_rad = std::max(max_error_rad, angle_between(estimate.X_ObjectHand.linear(), R));
    }
  }
  EXPECT_LT(max_error_m, 1e-4);
  EXPECT_LT(max_error_rad, 1e-3);
}

TEST(WristFilter, AddsNoLagToACleanMinimumJerkReach) {
  WristFilter filter;
  double max_error_m = 0.0;
  double max_noise_estimate_m = 0.0;
  for (int k = 0; k < 150; ++k) {
    const double t_s = k * kSample_s;
    const Pose truth = pose_at(Vector3(minimum_jerk(0.4, 1.0, t_s), 0.0, 0.2));
    const WristEstimate estimate = filter.update(truth, k * kSampleNs);
    max_error_m =
        std::max(max_error_m, (estimate.X_ObjectHand.translation() - truth.translation()).norm());
    max_noise_estimate_m = std::max(max_noise_estimate_m, estimate.input_position_noise_m);
  }
  // The reach peaks at 0.75 m/s and 5.8 m/s^2; the filter stays within 0.2 mm.
  EXPECT_LT(max_error_m, 2e-4);
  EXPECT_LT(max_noise_estimate_m, 2e-4);
}

struct NoisyStill {
  double position_noise_m;
  double angle_noise_rad;
  // The filtered RMS over the raw one at rest: the noisier the stream, the
  // more the motion model outweighs it (the Kalman trade-off).
  double max_rms_ratio;
};

class WristFilterNoise : public ::testing::TestWithParam<NoisyStill> {};

TEST_P(WristFilterNoise, EstimatesTheNoiseOnLineAndReducesIt) {
  const NoisyStill noise = GetParam();
  std::mt19937_64 random(7);
  std::normal_distribution<double> normal(0.0, 1.0);
  WristFilter filter;
  const Pose truth =
      pose_at(Vector3(0.1, 0.2, 0.3),
              Eigen::AngleAxisd(0.4, Vector3(1, 1, 0).normalized()).toRotationMatrix());
  double raw_sq_m2 = 0.0;
  double filtered_sq_m2 = 0.0;
  double raw_sq_rad2 = 0.0;
  double filtered_sq_rad2 = 0.0;
  WristEstimate estimate;
  int counted = 0;
  for (int k = 0; k < 1000; ++k) {
    const Vector3 dp(noise.position_noise_m * normal(random),
                     noise.position_noise_m * normal(random),
                     noise.position_noise_m * normal(random));
    const Vector3 dr(noise.angle_noise_rad * normal(random), noise.angle_noise_rad * normal(random),
                     noise.angle_noise_rad * normal(random));
    const Matrix3 R_noisy =
        truth.linear() * Eigen::AngleAxisd(dr.norm(), dr.normalized()).toRotationMatrix();
    const Pose measured = pose_at(truth.translation() + dp, R_noisy);
    estimate = filter.update(measured, k * kSampleNs);
    if (k >= 300) {  // after 3 s (six noise time constants)
      ++counted;
      raw_sq_m2 += dp.squaredNorm();
      filtered_sq_m2 += (estimate.X_ObjectHand.translation() - truth.translation()).squaredNorm();
      raw_sq_rad2 += dr.squaredNorm();
      const double error_rad = angle_between(estimate.X_ObjectHand.linear(), truth.linear());
      filtered_sq_rad2 += error_rad * error_rad;
    }
  }
  EXPECT_NEAR(estimate.input_position_noise_m, noise.position_noise_m,
              0.25 * noise.position_noise_m);
  EXPECT_NEAR(estimate.input_angle_noise_rad, noise.angle_noise_rad, 0.25 * noise.angle_noise_rad);
  const double filtered_rms_m = std::sqrt(filtered_sq_m2 / counted);
  const double filtered_rms_rad = std::sqrt(filtered_sq_rad2 / counted);
  EXPECT_LT(filtered_rms_m, noise.max_rms_ratio * std::sqrt(raw_sq_m2 / counted));
  EXPECT_LT(filtered_rms_rad, noise.max_rms_ratio * std::sqrt(raw_sq_rad2 / counted));
  // The filter's own sigma (per axis) says what is left, within a third.
  EXPECT_NEAR(estimate.position_sigma_m, filtered_rms_m / std::sqrt(3.0),
              0.35 * estimate.position_sigma_m);
  // The estimate's own sigma is what is left: below the input's.
  EXPECT_LT(estimate.position_sigma_m, noise.position_noise_m);
  EXPECT_LT(estimate.angle_sigma_rad, noise.angle_noise_rad);
}

// Up to the worst case: 10 mm and 3 degrees.
INSTANTIATE_TEST_SUITE_P(UpToTenMillimetresAndThreeDegrees, WristFilterNoise,
                         ::testing::Values(NoisyStill{0.002, 0.005, 0.85},
                                           NoisyStill{0.010, 0.0524, 0.55}));

TEST(WristFilter, ANoisyReachKeepsLessErrorThanTheRawInput) {
  std::mt19937_64 random(11);
  std::normal_distribution<double> normal(0.0, 0.010);
  WristFilter filter;
  double raw_sq = 0.0;
  double filtered_sq = 0.0;
  int counted = 0;
  for (int k = 0; k < 500; ++k) {
    const double t_s = k * kSample_s;
    // Still for 2 s (the noise estimate settles), then a 0.3 m reach in 1 s.
    const Vector3 p(minimum_jerk(0.3, 1.0, t_s - 2.0), 0.0, 0.2);
    const Vector3 dp(normal(random), normal(random), normal(random));
    const WristEstimate estimate = filter.update(pose_at(p + dp), k * kSampleNs);
    if (t_s >= 2.0) {
      ++counted;
      raw_sq += dp.squaredNorm();
      filtered_sq += (estimate.X_ObjectHand.translation() - p).squaredNorm();
    }
  }
  EXPECT_LT(std::sqrt(filtered_sq / counted), 0.6 * std::sqrt(raw_sq / counted));
}

// The price of smoothing: the lag under acceleration, averaged over 20
// noise draws so only the systematic part is left. A 0.3 m reach in 1 s
// (peak 0.56 m/s) after 2 s at rest: 3.3 mm at most at 10 mm of noise, none
// on a clean stream.
double mean_reach_lag_m(double noise_m) {
  constexpr int kDraws = 20;
  std::vector<double> mean_error_m(330, 0.0);
  for (int draw = 1; draw <= kDraws; ++draw) {
    std::mt19937_64 random(static_cast<std::uint64_t>(draw));
    std::normal_distribution<double> normal(0.0, 1.0);
    WristFilter filter;
    for (int k = 0; k < 330; ++k) {
      const Vector3 p(minimum_jerk(0.3, 1.0, k * kSample_s - 2.0), 0.0, 0.2);
      const Vector3 dp = noise_m * Vector3(normal(random), normal(random), normal(random));
      const WristEstimate estimate = filter.update(pose_at(p + dp), k * kSampleNs);
      mean_error_m[static_cast<std::size_t>(k)] +=
          (p.x() - estimate.X_ObjectHand.translation().x()) / kDraws;
    }
  }
  double lag_m = 0.0;
  for (std::size_t k = 200; k < mean_error_m.size(); ++k) {
    lag_m = std::max(lag_m, std::abs(mean_error_m[k]));
  }
  return lag_m;
}

TEST(WristFilter, LagsAReachOnlyAsMuchAsItsNoiseDemands) {
  EXPECT_LT(mean_reach_lag_m(0.0), 1e-4);
  EXPECT_LT(mean_reach_lag_m(0.010), 0.005);
}

TEST(WristFilter, PredictsAcrossADropoutAndRestartsAfterALongGap) {
  WristFilter filter;
  std::int64_t t_ns = 0;
  for (int k = 0; k < 50; ++k, t_ns += kSampleNs) {
    filter.update(pose_at(Vector3(0.3 * k * kSample_s, 0, 0)), t_ns);
  }
  // 200 ms without records while moving at 0.3 m/s: the first record after
  // it lands where constant velocity says, so the estimate is on it.
  const double t_after_s = 0.49 + 0.2;
  const WristEstimate after_dropout = filter.update(pose_at(Vector3(0.3 * t_after_s, 0, 0)),
                                                    static_cast<std::int64_t>(t_after_s * 1e9));
  EXPECT_NEAR(after_dropout.X_ObjectHand.translation().x(), 0.3 * t_after_s, 1e-4);
  // A second without records: the next pose is taken as it is.
  const Pose elsewhere = pose_at(Vector3(-0.2, 0.1, 0.0));
  const WristEstimate restarted =
      filter.update(elsewhere, static_cast<std::int64_t>((t_after_s + 1.0) * 1e9));
  EXPECT_LT((restarted.X_ObjectHand.translation() - elsewhere.translation()).norm(), 1e-12);
}

TEST(WristFilter, DisabledPassesThePoseThrough) {
  firmware::WristFilterConfig config;
  config.enabled = false;
  WristFilter filter(config);
  std::mt19937_64 random(3);
  std::normal_distribution<double> normal(0.0, 0.01);
  for (int k = 0; k < 100; ++k) {
    const Pose measured = pose_at(Vector3(normal(random), normal(random), normal(random)));
    const WristEstimate estimate = filter.update(measured, k * kSampleNs);
    EXPECT_TRUE(estimate.X_ObjectHand.isApprox(measured, 1e-15));
    EXPECT_EQ(estimate.position_sigma_m, 0.0);  // nothing widened by a filter that is off
    EXPECT_EQ(estimate.angle_sigma_rad, 0.0);
  }
}

TEST(WristFilter, UpdatesWithoutAllocating) {
  WristFilter filter;
  std::mt19937_64 random(5);
  std::normal_distribution<double> normal(0.0, 0.01);
  const test_support::AllocationScope scope;
  for (int k = 0; k < 1000; ++k) {
    filter.update(pose_at(Vector3(normal(random), normal(random), normal(random))), k * kSampleNs);
  }
  EXPECT_EQ(scope.allocations(), 0u);
}

}  // namespace
