// The posture wish in the pre-shape: the selection weighs it (with the same
// hysteresis under a noisy channel), and with no solution the fingers take
// the wished posture (issue 16 §1).
#include <gtest/gtest.h>

#include <array>
#include <random>

#include "doubles.hpp"
#include "firmware/interaction.hpp"
#include "firmware/solution_selection.hpp"

namespace {

using firmware_test::hand_at;
using firmware_test::solution_at;

planner::online::GraspSolution with_spread_amplitude(planner::online::GraspSolution solution,
                                                     double amplitude) {
  solution.amplitude_count = 2;
  solution.pregrasp_amplitudes[0] = amplitude;
  solution.pregrasp_amplitudes[1] = 0.5;
  return solution;
}

planner::online::PostureWish spread_wish(double amplitude) {
  planner::online::PostureWish wish;
  wish.amplitudes[0] = amplitude;
  wish.scales[0] = 3.14;
  wish.wished_mask = 0b01;
  wish.weight = 2.0;
  return wish;
}

}  // namespace

TEST(PostureWishSelection, AWishedPostureWinsOverASlightlyNearerOne) {
  firmware::SolutionSelector selector({}, 4);
  planner::online::SolutionSnapshot snapshot;
  // 1: 10 mm sideways, spread as in a power grasp; 2: 20 mm, as in a pinch.
  snapshot.solutions[0] = with_spread_amplitude(solution_at(1, 0.010, 0, 0, 0.1, {}), -1.0);
  snapshot.solutions[1] = with_spread_amplitude(solution_at(2, 0.020, 0, 0, 0.1, {}), 1.8);
  snapshot.solution_count = 2;
  EXPECT_EQ(selector.select(snapshot, hand_at(0, 0, -0.1))->solution_id, 1u) << "no wish: nearest";
  firmware::SolutionSelector wishing({}, 4);
  const planner::online::PostureWish pinch = spread_wish(2.0);
  const auto chosen = wishing.select(snapshot, hand_at(0, 0, -0.1), 0.0, 0.0, &pinch);
  ASSERT_TRUE(chosen.has_value());
  EXPECT_EQ(chosen->solution_id, 2u);
  EXPECT_NEAR(chosen->wish_distance, 0.2 / 3.14, 1e-12);
}

TEST(PostureWishSelection, ANoisyChannelDoesNotFlipTheChoice) {
  // Two solutions equally near, a wish halfway between them wobbling with
  // the channel's noise (sigma 0.05 of its span): the hysteresis holds.
  planner::online::SolutionSnapshot snapshot;
  snapshot.solutions[0] = with_spread_amplitude(solution_at(1, 0.010, 0, 0, 0.1, {}), 0.0);
  snapshot.solutions[1] = with_spread_amplitude(solution_at(2, -0.010, 0, 0, 0.1, {}), 0.4);
  snapshot.solution_count = 2;
  firmware::SolutionSelector selector({}, 4);
  std::mt19937_64 random(11);
  std::normal_distribution<double> noise(0.0, 0.05 * 3.14);
  std::uint64_t last = 0;
  int changes = 0;
  for (int cycle = 0; cycle < 2000; ++cycle) {
    planner::online::PostureWish wish = spread_wish(0.2 + noise(random));
    wish.noise = 0.05;  // what the channel's estimate reports for this noise
    const auto chosen = selector.select(snapshot, hand_at(0, 0, -0.1), 0.0, 0.0, &wish);
    ASSERT_TRUE(chosen.has_value());
    changes += cycle > 0 && chosen->solution_id != last ? 1 : 0;
    last = chosen->solution_id;
  }
  EXPECT_LE(changes, 2);
  // The same without the noise estimate flips (the test can fail).
  firmware::SolutionSelector blind({}, 4);
  int blind_changes = 0;
  for (int cycle = 0; cycle < 2000; ++cycle) {
    const planner::online::PostureWish wish = spread_wish(0.2 + noise(random));
    const auto chosen = blind.select(snapshot, hand_at(0, 0, -0.1), 0.0, 0.0, &wish);
    blind_changes += cycle > 0 && chosen->solution_id != last ? 1 : 0;
    last = chosen->solution_id;
  }
  EXPECT_GT(blind_changes, 10);
}

TEST(PostureWishInteraction, WithoutASolutionTheFingersTakeTheWishedPosture) {
  firmware::InteractionParams params = firmware_test::barrett_test_config().interaction_params();
  params.eigengrasps = firmware_test::barrett_like_basis();
  firmware::InteractionStateMachine machine{params};
  const std::array<double, 4> setpoint{0.7, 1.0, 1.0, 1.0};
  planner::online::SolutionSnapshot empty{};
  planner::online::PostureWish wish;
  wish.amplitudes[1] = 0.3;  // the three fingers together
  wish.scales[1] = 2.2;
  wish.wished_mask = 0b10;
  wish.weight = 2.0;
  firmware::InteractionInputs in;
  in.now_ns = 2'000'000;
  in.X_ObjectHand = hand_at(0, 0, -0.3);
  in.tracker_ok = true;
  in.snapshot = &empty;
  in.setpoint_rad = setpoint;
  in.posture_wish = &wish;
  const auto out = machine.step(in);
  EXPECT_EQ(machine.state(), firmware::InteractionState::approach);
  ASSERT_EQ(out.command.kind, firmware::HandCommandKind::position);
  EXPECT_DOUBLE_EQ(out.command.targets_rad[0], 0.7) << "the spread is not wished: it stays";
  for (std::size_t dof = 1; dof < 4; ++dof) {
    EXPECT_NEAR(out.command.targets_rad[dof], 0.79 + 0.3 / std::sqrt(3.0), 1e-12);
  }
  // No wish (a dead channel): the open posture, as without channels.
  in.posture_wish = nullptr;
  in.now_ns += 2'000'000;
  const auto open = machine.step(in);
  for (std::size_t dof = 1; dof < 4; ++dof) {
    EXPECT_DOUBLE_EQ(open.command.targets_rad[dof], 0.0);
  }
}
