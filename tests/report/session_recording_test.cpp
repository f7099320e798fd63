// The HTML report's recording: a long session's samples and solutions cost
// no allocation after the recording is made (so resident memory stays flat
// in the soak with --html), its capacity bounds hold (a full recording is
// thinned to every other sample, so a run of any length fits), and its single
// precision keeps poses and DOFs to well under the report's 0.1 mm.
#include "firmware/session_recording.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <memory>

#include "test_support/allocation_counter.hpp"

namespace {

using firmware::SessionRecording;

firmware::HandPosture posture(double base_rad) {
  firmware::HandPosture p;
  p.dof_count = 4;
  for (std::size_t d = 0; d < 4; ++d) {
    p.dofs_rad[d] = base_rad + 0.1 * static_cast<double>(d);
    p.breakaway_at_rad[d] = d == 2 ? 0.7 : std::nan("");
  }
  return p;
}

// The best solution (id 7) stays; two new ones come each sample.
planner::online::SolutionSnapshot snapshot_of_sample(std::uint64_t sample) {
  planner::online::SolutionSnapshot snapshot{};
  snapshot.solution_count = 3;
  const std::array<std::uint64_t, 3> ids = {7, 100 + 2 * sample, 101 + 2 * sample};
  for (std::uint32_t i = 0; i < 3; ++i) {
    snapshot.solutions[i].solution_id = ids[i];
    snapshot.solutions[i].dof_count = 4;
    snapshot.solutions[i].epsilon = 0.1 + 0.01 * i;
  }
  return snapshot;
}

TEST(SessionRecording, SamplesEveryTwentyMillisecondsOrSparserForLongSessions) {
  EXPECT_DOUBLE_EQ(SessionRecording(5.0).period_s(), 0.02);
  // 600 s / 6000 frames.
  EXPECT_DOUBLE_EQ(SessionRecording(600.0).period_s(), 0.1);
}

TEST(SessionRecording, ATenMinuteSessionAllocatesNothingAfterTheRecordingIsMade) {
  const auto recording = std::make_unique<SessionRecording>(600.0);
  const planner::Pose X = planner::Pose(Eigen::Translation3d(0.1, -0.2, 0.3) *
                                        Eigen::AngleAxisd(0.4, planner::Vector3::UnitY()));
  firmware::ControlTelemetry telemetry{};
  telemetry.has_selection = true;
  const std::size_t samples = 7000;  // more than the 6002 allocated: thinned once
  test_support::AllocationScope scope;
  for (std::size_t i = 0; i < samples; ++i) {
    // Two new solution ids a sample: past kMaxSolutions after ~1000 samples.
    const auto snapshot = snapshot_of_sample(i);
    recording->sample(0.1 * static_cast<double>(i), X, posture(0.01 * static_cast<double>(i % 50)),
                      posture(0.2), telemetry, firmware::LifecycleState::armed, snapshot, i, 8 * i);
  }
  EXPECT_EQ(scope.allocations(), 0U);
  // 6002 thinned to 3001 at the 6003rd, then 998 more.
  EXPECT_EQ(recording->samples().size(), 3001U + 998U);
  EXPECT_DOUBLE_EQ(recording->period_s(), 0.2);
  EXPECT_EQ(recording->solutions().size(), SessionRecording::kMaxSolutions);
  EXPECT_EQ(recording->solutions_not_kept(), 1 + 2 * samples - SessionRecording::kMaxSolutions);
  // The solution seen in every sample is kept once and keeps its index; the
  // new ones get the next slots until the slots run out.
  for (const firmware::RecordedSample& sample : recording->samples()) {
    ASSERT_EQ(sample.ghosts[0], 0);
  }
  EXPECT_EQ(recording->solutions()[0].id, 7U);
  // Sample 1 is the third taken (after thinning): ids 104 and 105.
  EXPECT_EQ(recording->samples()[1].ghosts[1], 5);
  EXPECT_EQ(recording->solutions()[5].id, 104U);
  EXPECT_EQ(recording->samples().back().ghosts[1], -1);  // not kept
  EXPECT_FLOAT_EQ(recording->samples()[0].best_epsilon, 0.12F);
}

// handctl's run without --duration-s: 6000 samples at 20 ms, then every
// other one kept and 40 ms, and so on; the frames stay evenly spaced and
// cover the whole run.
TEST(SessionRecording, ARunOfUnknownLengthIsThinnedAndStaysEvenlySpaced) {
  const auto recording = std::make_unique<SessionRecording>(0.0);
  EXPECT_DOUBLE_EQ(recording->period_s(), 0.02);
  firmware::ControlTelemetry telemetry{};
  const planner::online::SolutionSnapshot none{};
  double t_s = 0.0;
  // Full (6000) at 20 ms, thinned by the 6001st to 3001; full again 2999
  // samples later at 40 ms, thinned by the 9001st: 80 ms.
  const std::size_t taken = 9001;
  for (std::size_t i = 0; i < taken; ++i) {
    recording->sample(t_s, planner::Pose::Identity(), posture(0.0), posture(0.0), telemetry,
                      firmware::LifecycleState::armed, none, i, 0);
    t_s += recording->period_s();  // as the callers do: the next one a period later
  }
  const auto samples = recording->samples();
  ASSERT_LE(samples.size(), firmware::kMaxReportFrames);
  EXPECT_GE(samples.size(), firmware::kMaxReportFrames / 2);
  EXPECT_DOUBLE_EQ(recording->period_s(), 0.08);
  EXPECT_FLOAT_EQ(samples.front().t_s, 0.0F);
  EXPECT_NEAR(samples.back().t_s, t_s - recording->period_s(), 1e-3);
  for (std::size_t i = 1; i < samples.size(); ++i) {
    ASSERT_NEAR(samples[i].t_s - samples[i - 1].t_s, 0.08, 1e-3) << "at frame " << i;
  }
}

TEST(SessionRecording, KeepsPosesAndDofsWellUnderATenthOfAMillimetre) {
  const planner::Pose X =
      planner::Pose(Eigen::Translation3d(0.123456, -0.2, 0.3) *
                    Eigen::AngleAxisd(2.5, planner::Vector3(1, 2, 3).normalized()));
  const firmware::HandPosture p = posture(0.3);
  const firmware::CompactHand hand = firmware::CompactHand::of(X, p);
  const planner::Pose back = hand.pose();
  EXPECT_LT((back.translation() - X.translation()).norm(), 1e-7);
  EXPECT_LT((back.linear() - X.linear()).norm(), 1e-6);
  const firmware::HandPosture q = hand.posture();
  ASSERT_EQ(q.dof_count, 4U);
  for (std::size_t d = 0; d < 4; ++d) {
    EXPECT_NEAR(q.dofs_rad[d], p.dofs_rad[d], 1e-6);
  }
  EXPECT_NEAR(q.breakaway_at_rad[2], 0.7, 1e-6);
  EXPECT_TRUE(std::isnan(q.breakaway_at_rad[0]));
}

}  // namespace
