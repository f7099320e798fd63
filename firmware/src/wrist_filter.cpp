#include "firmware/wrist_filter.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

namespace firmware {

namespace {

// The first sample's value is taken as it is (its variance this small); its
// rate is unknown: 1 m/s and 3 rad/s standard deviation (a reach, a turn).
constexpr double kStartPositionVariance_m2 = 1e-8;
constexpr double kStartRateVariance_m2_per_s2 = 1.0;
constexpr double kStartAngleVariance_rad2 = 1e-8;
constexpr double kStartAngularRateVariance_rad2_per_s2 = 9.0;
// The smallest measurement variance used (1 um, 1 urad): keeps the gain
// just under one on a perfectly clean (repeated) stream, and the estimate's
// sigma, which widens the controller's tolerances, at a micrometre there.
constexpr double kMinPositionVariance_m2 = 1e-12;
constexpr double kMinAngleVariance_rad2 = 1e-12;

planner::Vector3 rotation_vector(const planner::Matrix3& R) noexcept {
  const Eigen::AngleAxisd angle_axis(R);
  return angle_axis.angle() * angle_axis.axis();
}

planner::Matrix3 rotation_of(const planner::Vector3& rotation_vector_rad) noexcept {
  const double angle_rad = rotation_vector_rad.norm();
  if (angle_rad < 1e-12) {
    return planner::Matrix3::Identity();
  }
  return Eigen::AngleAxisd(angle_rad, rotation_vector_rad / angle_rad).toRotationMatrix();
}

}  // namespace

void ConstantVelocityAxis::reset(double value_now, double value_variance,
                                 double rate_variance) noexcept {
  value = value_now;
  rate = 0.0;
  p_value_value = value_variance;
  p_value_rate = 0.0;
  p_rate_rate = rate_variance;
}

void ConstantVelocityAxis::predict(double dt_s, double q) noexcept {
  value += rate * dt_s;
  // P = F P F^T + Q, F = [1 dt; 0 1], Q = q [dt^3/3 dt^2/2; dt^2/2 dt].
  const double dt2 = dt_s * dt_s;
  p_value_value += 2.0 * dt_s * p_value_rate + dt2 * p_rate_rate + q * dt2 * dt_s / 3.0;
  p_value_rate += dt_s * p_rate_rate + q * dt2 / 2.0;
  p_rate_rate += q * dt_s;
}

void ConstantVelocityAxis::update(double measured, double r) noexcept {
  const double innovation = measured - value;
  const double s = p_value_value + r;
  const double gain_value = p_value_value / s;
  const double gain_rate = p_value_rate / s;
  value += gain_value * innovation;
  rate += gain_rate * innovation;
  // P = (I - K H) P, H = [1 0].
  const double p_vv = p_value_value;
  const double p_vr = p_value_rate;
  p_value_value = (1.0 - gain_value) * p_vv;
  p_value_rate = (1.0 - gain_value) * p_vr;
  p_rate_rate -= gain_rate * p_vr;
}

void WristFilter::estimate_noise(const planner::Pose& X_measured, std::int64_t time_ns,
                                 double blend) noexcept {
  // The third difference of four evenly spaced samples, z3 - 3 z2 + 3 z1 - z0:
  // white noise of variance s^2 gives 20 s^2; a reaching wrist's motion gives
  // jerk * dt^3 (about 0.05 mm at 100 Hz), so the estimate needs no model.
  if (history_count_ < history_.size()) {
    history_[history_count_] = X_measured;
    history_time_ns_[history_count_] = time_ns;
    ++history_count_;
    return;
  }
  const double dt0 = static_cast<double>(history_time_ns_[1] - history_time_ns_[0]);
  const double dt1 = static_cast<double>(history_time_ns_[2] - history_time_ns_[1]);
  const double dt2 = static_cast<double>(time_ns - history_time_ns_[2]);
  const bool even = std::abs(dt1 - dt0) <= 0.1 * dt0 && std::abs(dt2 - dt0) <= 0.1 * dt0;
  if (even) {
    const planner::Vector3 d3_m = X_measured.translation() - 3.0 * history_[2].translation() +
                                  3.0 * history_[1].translation() - history_[0].translation();
    // Rotations as rotation vectors about the newest earlier sample.
    const planner::Matrix3 R_reference_inverse = history_[2].linear().transpose();
    auto about_reference = [&](const planner::Matrix3& R) {
      return rotation_vector(R_reference_inverse * R);
    };
    const planner::Vector3 d3_rad = about_reference(X_measured.linear()) +
                                    3.0 * about_reference(history_[1].linear()) -
                                    about_reference(history_[0].linear());
    position_noise_variance_ += blend * (d3_m.squaredNorm() / 60.0 - position_noise_variance_);
    angle_noise_variance_ += blend * (d3_rad.squaredNorm() / 60.0 - angle_noise_variance_);
  }
  history_[0] = history_[1];
  history_[1] = history_[2];
  history_[2] = X_measured;
  history_time_ns_[0] = history_time_ns_[1];
  history_time_ns_[1] = history_time_ns_[2];
  history_time_ns_[2] = time_ns;
}

WristEstimate WristFilter::update(const planner::Pose& X_ObjectHand_measured,
                                  std::int64_t time_ns) noexcept {
  const planner::Vector3 p_measured = X_ObjectHand_measured.translation();
  const planner::Matrix3 R_measured = X_ObjectHand_measured.linear();
  if (!config_.enabled) {
    WristEstimate pass_through;
    pass_through.X_ObjectHand = X_ObjectHand_measured;
    return pass_through;
  }
  const double dt_s = static_cast<double>(time_ns - last_time_ns_) * 1e-9;
  if (started_ && dt_s <= 0.0) {
    return estimate();  // a repeated (or older) time stamp: no new motion to filter
  }
  if (!started_ || dt_s > config_.max_gap_s) {
    // Start (or start again): the sample as it is; the noise estimate stays.
    for (std::size_t axis = 0; axis < 3; ++axis) {
      position_[axis].reset(p_measured[static_cast<Eigen::Index>(axis)], kStartPositionVariance_m2,
                            kStartRateVariance_m2_per_s2);
      angle_[axis].reset(0.0, kStartAngleVariance_rad2, kStartAngularRateVariance_rad2_per_s2);
    }
    R_ObjectHand_ = R_measured;
    started_ = true;
    last_time_ns_ = time_ns;
    history_count_ = 0;
    estimate_noise(X_ObjectHand_measured, time_ns, 0.0);
    return estimate();
  }
  last_time_ns_ = time_ns;
  estimate_noise(X_ObjectHand_measured, time_ns,
                 1.0 - std::exp(-dt_s / config_.noise_time_constant_s));
  const double position_r = std::max(kMinPositionVariance_m2, position_noise_variance_);
  const double angle_r = std::max(kMinAngleVariance_rad2, angle_noise_variance_);

  for (std::size_t axis = 0; axis < 3; ++axis) {
    position_[axis].predict(dt_s, config_.acceleration_density_m2_per_s3);
    position_[axis].update(p_measured[static_cast<Eigen::Index>(axis)], position_r);
  }

  // Orientation: propagate the rotation by the rates, then filter the
  // measured rotation's error angles about the predicted one.
  planner::Vector3 turn_rad;
  for (std::size_t axis = 0; axis < 3; ++axis) {
    angle_[axis].value = 0.0;
    angle_[axis].predict(dt_s, config_.angular_acceleration_density_rad2_per_s3);
    turn_rad[static_cast<Eigen::Index>(axis)] = angle_[axis].value;
  }
  R_ObjectHand_ = R_ObjectHand_ * rotation_of(turn_rad);
  const planner::Vector3 error_rad = rotation_vector(R_ObjectHand_.transpose() * R_measured);
  planner::Vector3 correction_rad;
  for (std::size_t axis = 0; axis < 3; ++axis) {
    angle_[axis].value = 0.0;
    angle_[axis].update(error_rad[static_cast<Eigen::Index>(axis)], angle_r);
    correction_rad[static_cast<Eigen::Index>(axis)] = angle_[axis].value;
    angle_[axis].value = 0.0;
  }
  R_ObjectHand_ = R_ObjectHand_ * rotation_of(correction_rad);
  // Keep the rotation a rotation over hours of products.
  R_ObjectHand_ = Eigen::Quaterniond(R_ObjectHand_).normalized().toRotationMatrix();
  return estimate();
}

WristEstimate WristFilter::estimate() const noexcept {
  WristEstimate out;
  out.X_ObjectHand.linear() = R_ObjectHand_;
  out.X_ObjectHand.translation() =
      planner::Vector3(position_[0].value, position_[1].value, position_[2].value);
  out.input_position_noise_m = std::sqrt(position_noise_variance_);
  out.input_angle_noise_rad = std::sqrt(angle_noise_variance_);
  double position_variance = 0.0;
  double angle_variance = 0.0;
  for (std::size_t axis = 0; axis < 3; ++axis) {
    position_variance = std::max(position_variance, position_[axis].p_value_value);
    angle_variance = std::max(angle_variance, angle_[axis].p_value_value);
  }
  out.position_sigma_m = std::sqrt(position_variance);
  out.angle_sigma_rad = std::sqrt(angle_variance);
  return out;
}

}  // namespace firmware
