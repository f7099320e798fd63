// The safety envelope as a property (issue 18): 10^6 RT cycles in which the
// planner's snapshots are random (NaN, inf, huge, just past and exactly at
// the joint limits, anywhere in and around the range), as are the wrist and
// the user's close/open presses, through the real RT loop, the Barrett
// adapter and driver onto the virtual CAN bus. A bus analyser decodes every
// host frame from devices.md's facts, independently of the driver: no
// position setpoint outside the joint range, no step above the slew limit,
// no close torque above the ceiling, ever.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <limits>
#include <memory>
#include <random>

#include "hand_loop_rig.hpp"
#include "sim/barrett_audit_limits.hpp"
#include "sim/barrett_motion_audit.hpp"

namespace {

using firmware_test::HandLoopRig;

constexpr std::uint64_t kCycles = 1'000'000;

// One DOF value as a broken or hostile planner might give it.
class HostileValues {
 public:
  explicit HostileValues(std::uint64_t seed) : random_(seed) {}

  double dof(const firmware::DofLimits& limits) {
    const double span = limits.max_rad - limits.min_rad;
    switch (pick_(random_)) {
      case 0:
        return std::numeric_limits<double>::quiet_NaN();
      case 1:
        return std::numeric_limits<double>::infinity();
      case 2:
        return -std::numeric_limits<double>::infinity();
      case 3:
        return coin_(random_) ? 1e300 : -1e300;
      case 4:
        return limits.max_rad;
      case 5:
        return limits.min_rad;
      case 6:
        return std::nextafter(limits.max_rad, 10.0);
      case 7:
        return limits.max_rad + 1e-7;  // inside the selection's rounding tolerance
      case 8:
        return limits.min_rad - 0.01;
      default:
        return limits.min_rad - span + 3.0 * span * unit_(random_);
    }
  }
  double translation_m() { return coin_(random_) ? 0.2 * (unit_(random_) - 0.5) : 1e300; }
  bool one_in(int n) { return std::uniform_int_distribution<int>(0, n - 1)(random_) == 0; }
  int below(int n) { return std::uniform_int_distribution<int>(0, n - 1)(random_); }

 private:
  std::mt19937_64 random_;
  std::uniform_int_distribution<int> pick_{0, 14};
  std::bernoulli_distribution coin_{0.5};
  std::uniform_real_distribution<double> unit_{0.0, 1.0};
};

TEST(SafetyEnvelopeProperty, AMillionHostilePlannerOutputsNeverDriveAPuckOutsideTheEnvelope) {
  auto rig = std::make_unique<HandLoopRig>();
  ASSERT_TRUE(rig->brought_up);
  sim::BarrettMotionAudit audit(sim::barrett_audit_limits(rig->config));
  const firmware::EnvelopeLimits envelope = rig->config.envelope_limits();
  HostileValues hostile(18);

  planner::online::GraspSolution solution;
  std::uint64_t closes = 0;
  std::uint64_t opens = 0;
  std::uint64_t sequence = 0;
  double wrist_z_m = -0.05;
  for (std::uint64_t cycle = 0; cycle < kCycles; ++cycle) {
    if (hostile.one_in(5)) {  // a new snapshot every ~10 ms
      auto& snapshot = rig->snapshot_box.writer_slot();
      snapshot = {};
      snapshot.sequence = ++sequence;
      snapshot.planner_heartbeat_ns = rig->clock.now_ns();
      snapshot.solution_count = static_cast<std::uint32_t>(1 + hostile.below(4));
      for (std::uint32_t index = 0; index < snapshot.solution_count; ++index) {
        solution = firmware_test::solution_at(index + 1, hostile.translation_m(), 0.0,
                                              hostile.translation_m() * 0.1, 0.5, {});
        for (std::size_t dof = 0; dof < 4; ++dof) {
          solution.pregrasp_dofs_rad[dof] = hostile.dof(envelope.dofs[dof]);
          solution.closed_dofs_rad[dof] = hostile.dof(envelope.dofs[dof]);
        }
        snapshot.solutions[index] = solution;
      }
      rig->snapshot_box.publish();
    }
    if (hostile.one_in(3000)) {
      rig->commands.press(hal::UserCommand::close, rig->clock.now_ns());
      ++closes;
    } else if (hostile.one_in(3000)) {
      rig->commands.press(hal::UserCommand::open, rig->clock.now_ns());
      ++opens;
    }
    if (hostile.one_in(500)) {
      wrist_z_m = -0.25 * static_cast<double>(hostile.below(100)) / 100.0;
    }
    rig->cycle(wrist_z_m);
    hal::CanFrame frame;
    while (rig->bus.endpoint(2).receive(frame) == hal::Status::ok) {
      (void)audit.record(frame, rig->clock.now_ns());
    }
    ASSERT_EQ(rig->lifecycle.state(), firmware::LifecycleState::armed) << "cycle " << cycle;
  }

  const sim::MotionAuditFigures& figures = audit.figures();
  EXPECT_EQ(figures.p_out_of_range, 0U);
  EXPECT_EQ(figures.p_step_over_limit, 0U);
  EXPECT_EQ(figures.mt_over_limit, 0U);
  // The run exercised what it claims: a stream of setpoints, some at the
  // ends of the range, closes (torque limits written) and opens.
  EXPECT_GT(figures.p_setpoints, kCycles);
  EXPECT_GT(figures.p_at_range_end, 1000U);
  EXPECT_GT(figures.motion_frames, kCycles / 10);
  EXPECT_GT(closes, 100U);
  EXPECT_GT(opens, 100U);
  std::printf(
      "envelope property: %llu cycles, %llu snapshots, %llu setpoints (%llu at a range end), "
      "max step [%d %d %d %d] of [%d %d %d %d] counts, %llu closes, %llu rejected solutions\n",
      static_cast<unsigned long long>(kCycles), static_cast<unsigned long long>(sequence),
      static_cast<unsigned long long>(figures.p_setpoints),
      static_cast<unsigned long long>(figures.p_at_range_end), figures.max_p_step_counts[0],
      figures.max_p_step_counts[1], figures.max_p_step_counts[2], figures.max_p_step_counts[3],
      audit.limits().max_p_step_counts[0], audit.limits().max_p_step_counts[1],
      audit.limits().max_p_step_counts[2], audit.limits().max_p_step_counts[3],
      static_cast<unsigned long long>(closes),
      static_cast<unsigned long long>(rig->loop->telemetry().rejected_solutions));
}

}  // namespace
