// Safety envelope: whatever the targets (NaN, inf, huge jumps, out of range),
// the setpoint respects position, speed, step and acceleration bounds.
#include "firmware/safety_envelope.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <random>
#include <vector>

namespace {

constexpr double kPeriod_s = 0.002;
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

firmware::EnvelopeLimits test_limits() {
  firmware::EnvelopeLimits limits;
  limits.dof_count = 2;
  limits.dofs[0] = {0.0, 2.4, 2.0, 40.0, 0.02};    // a finger
  limits.dofs[1] = {-1.0, 1.0, 1.0, 10.0, 0.001};  // step bound tighter than speed * period
  limits.max_close_torque_nm = 0.6;
  return limits;
}

// Checks one cycle's bounds; previous positions and speeds are updated.
void expect_within_envelope(const firmware::EnvelopeLimits& limits,
                            std::span<const double> setpoint, std::array<double, 2>& previous,
                            std::array<double, 2>& previous_speed, bool check_acceleration) {
  for (std::size_t dof = 0; dof < 2; ++dof) {
    const firmware::DofLimits& limit = limits.dofs[dof];
    ASSERT_TRUE(std::isfinite(setpoint[dof]));
    ASSERT_GE(setpoint[dof], limit.min_rad);
    ASSERT_LE(setpoint[dof], limit.max_rad);
    const double step = setpoint[dof] - previous[dof];
    ASSERT_LE(std::abs(step),
              std::min(limit.max_velocity_rad_s * kPeriod_s, limit.max_step_rad) + 1e-12);
    const double speed = step / kPeriod_s;
    if (check_acceleration) {
      ASSERT_LE(std::abs(speed - previous_speed[dof]),
                limit.max_acceleration_rad_s2 * kPeriod_s + 1e-9);
    }
    previous[dof] = setpoint[dof];
    previous_speed[dof] = speed;
  }
}

TEST(SafetyEnvelope, AdversarialTargetsNeverLeaveTheEnvelope) {
  const firmware::EnvelopeLimits limits = test_limits();
  firmware::SafetyEnvelope envelope(limits, kPeriod_s);
  const std::array<double, 2> start{1.0, 0.0};
  envelope.reset(start);
  std::array<double, 2> previous = start;
  std::array<double, 2> previous_speed{0.0, 0.0};

  std::mt19937 random(42);
  std::uniform_real_distribution<double> anywhere(-1e6, 1e6);
  const std::vector<double> nasty{kNaN, kInf, -kInf, 1e300, -1e300, 3.0, -3.0, 0.0, 2.4, -1.0};
  std::uniform_int_distribution<std::size_t> pick(0, nasty.size());
  for (int cycle = 0; cycle < 200'000; ++cycle) {
    std::array<double, 2> targets{};
    for (double& target : targets) {
      const std::size_t choice = pick(random);
      target = choice == nasty.size() ? anywhere(random) : nasty[choice];
    }
    const auto setpoint = envelope.apply(targets);
    // The position bound has priority over acceleration only when the
    // braking profile overshoots at a limit; check acceleration elsewhere.
    bool at_limit = false;
    for (std::size_t dof = 0; dof < 2; ++dof) {
      at_limit = at_limit || setpoint[dof] == limits.dofs[dof].min_rad ||
                 setpoint[dof] == limits.dofs[dof].max_rad;
    }
    expect_within_envelope(limits, setpoint, previous, previous_speed, !at_limit);
  }
  EXPECT_GT(envelope.rejected_targets(), 0U);
}

TEST(SafetyEnvelope, NonFiniteTargetHoldsThePosition) {
  firmware::SafetyEnvelope envelope(test_limits(), kPeriod_s);
  const std::array<double, 2> start{1.0, 0.5};
  envelope.reset(start);
  const std::array<double, 2> targets{kNaN, kInf};
  const auto setpoint = envelope.apply(targets);
  EXPECT_DOUBLE_EQ(setpoint[0], 1.0);
  EXPECT_DOUBLE_EQ(setpoint[1], 0.5);
  EXPECT_EQ(envelope.rejected_targets(), 2U);
}

TEST(SafetyEnvelope, HugeJumpIsSlewedAndReachesTheClampedTarget) {
  const firmware::EnvelopeLimits limits = test_limits();
  firmware::SafetyEnvelope envelope(limits, kPeriod_s);
  const std::array<double, 2> start{0.0, 0.0};
  envelope.reset(start);
  std::array<double, 2> previous = start;
  std::array<double, 2> previous_speed{0.0, 0.0};
  const std::array<double, 2> targets{1e9, 0.5};
  for (int cycle = 0; cycle < 5000; ++cycle) {
    expect_within_envelope(limits, envelope.apply(targets), previous, previous_speed,
                           previous[0] < limits.dofs[0].max_rad);
  }
  EXPECT_DOUBLE_EQ(envelope.setpoint()[0], 2.4);  // clamped to the joint limit
  EXPECT_NEAR(envelope.setpoint()[1], 0.5, 1e-9);
}

TEST(SafetyEnvelope, FirstStepFromRestIsBoundedByAcceleration) {
  const firmware::EnvelopeLimits limits = test_limits();
  firmware::SafetyEnvelope envelope(limits, kPeriod_s);
  const std::array<double, 2> start{1.0, 0.0};
  envelope.reset(start);
  const std::array<double, 2> targets{2.0, 0.0};
  const auto setpoint = envelope.apply(targets);
  EXPECT_NEAR(setpoint[0] - 1.0, 40.0 * kPeriod_s * kPeriod_s, 1e-12);
}

TEST(SafetyEnvelope, ResetClampsAnOutOfRangeMeasurement) {
  firmware::SafetyEnvelope envelope(test_limits(), kPeriod_s);
  const std::array<double, 2> measured{5.0, kNaN};
  envelope.reset(measured);
  EXPECT_DOUBLE_EQ(envelope.setpoint()[0], 2.4);
  EXPECT_DOUBLE_EQ(envelope.setpoint()[1], -1.0);
}

TEST(SafetyEnvelope, CloseTorqueIsClampedIntoTheLimit) {
  firmware::SafetyEnvelope envelope(test_limits(), kPeriod_s);
  EXPECT_DOUBLE_EQ(envelope.limit_close_torque(0.3), 0.3);
  EXPECT_DOUBLE_EQ(envelope.limit_close_torque(50.0), 0.6);
  EXPECT_DOUBLE_EQ(envelope.limit_close_torque(-1.0), 0.0);
  EXPECT_DOUBLE_EQ(envelope.limit_close_torque(kNaN), 0.0);
  EXPECT_DOUBLE_EQ(envelope.limit_close_torque(kInf), 0.6);
}

}  // namespace
