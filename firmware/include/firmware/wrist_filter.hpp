// The wrist estimate the controller acts on, from the tracker's hand poses:
// an adaptive constant-velocity Kalman filter, per axis on the position and
// per axis on the orientation's error rotation vector (the measured rotation
// relative to the predicted one, a multiplicative error state).
//
// The measurement noise is not configured: it is estimated on line from the
// stream itself, independent of the filter's state, by the third difference
// of four evenly spaced samples (white noise of variance s^2 gives 20 s^2 per
// axis; a reaching wrist's motion only its jerk times dt^3, about 0.05 mm at
// the Flock's 100 Hz), averaged over noise_time_constant_s and the three
// axes. On clean input the estimate stays near zero, the gain near one, and
// the filter adds no lag; a constant velocity is followed without lag at any
// noise level (the model's own motion). Only on noisy input does the gain
// drop, trading the noise for lag under acceleration.
//
// A gap longer than max_gap_s (a silent tracker) starts the estimate again
// from the next sample; shorter gaps are predicted across (the covariance
// grows, so the first sample after a dropout counts more).
//
// \note real-time safe: fixed-size state, no allocation, no exceptions.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>

#include "planner/core/pose.hpp"

namespace firmware {

struct WristFilterConfig {
  bool enabled = true;
  // Process noise: the spectral density of the wrist's acceleration, white
  // (q of the constant-velocity model). Larger follows a reach's starts and
  // stops more closely on a noisy stream, smaller smooths more
  // (tests/firmware/wrist_filter_test.cpp measures both at 10 mm noise).
  double acceleration_density_m2_per_s3 = 0.5;
  double angular_acceleration_density_rad2_per_s3 = 20.0;
  double noise_time_constant_s = 0.5;  // the noise estimate's averaging time
  double max_gap_s = 0.25;             // longer silence: start again
};

struct WristEstimate {
  planner::Pose X_ObjectHand = planner::Pose::Identity();
  // The input's noise as estimated on line (standard deviation per axis).
  double input_position_noise_m = 0.0;
  double input_angle_noise_rad = 0.0;
  // The estimate's own uncertainty (standard deviation per axis, after the
  // update): what remains of the noise in X_ObjectHand.
  double position_sigma_m = 0.0;
  double angle_sigma_rad = 0.0;
};

// One axis of a constant-velocity model: value and rate with their 2x2
// covariance. The value is the axis' position, or for the orientation its
// error angle (zero after each update folds it into the rotation).
struct ConstantVelocityAxis {
  double value = 0.0;
  double rate = 0.0;
  double p_value_value = 0.0;
  double p_value_rate = 0.0;
  double p_rate_rate = 0.0;

  void reset(double value_now, double value_variance, double rate_variance) noexcept;
  // Advance dt_s with white acceleration of density q.
  void predict(double dt_s, double q) noexcept;
  // Fold in a measured value with noise variance r.
  void update(double measured, double r) noexcept;
};

class WristFilter {
 public:
  explicit WristFilter(const WristFilterConfig& config = {}) noexcept : config_(config) {}

  // A new tracker pose measured at time_ns (disabled: the pose as it is,
  // with no uncertainty). \note real-time safe
  WristEstimate update(const planner::Pose& X_ObjectHand_measured, std::int64_t time_ns) noexcept;

  const WristFilterConfig& config() const noexcept { return config_; }

 private:
  WristEstimate estimate() const noexcept;
  void estimate_noise(const planner::Pose& X_measured, std::int64_t time_ns, double blend) noexcept;

  WristFilterConfig config_;
  bool started_ = false;
  std::int64_t last_time_ns_ = 0;
  std::array<ConstantVelocityAxis, 3> position_{};
  std::array<ConstantVelocityAxis, 3> angle_{};  // error angles about the estimate's axes
  planner::Matrix3 R_ObjectHand_ = planner::Matrix3::Identity();
  // The noise estimate (variance per axis, m^2 and rad^2) and the last three
  // measurements it differences.
  double position_noise_variance_ = 0.0;
  double angle_noise_variance_ = 0.0;
  std::array<planner::Pose, 3> history_{};
  std::array<std::int64_t, 3> history_time_ns_{};
  std::size_t history_count_ = 0;
};

}  // namespace firmware
