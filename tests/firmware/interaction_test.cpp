// Interaction state machine (paper §3): approach, pre-shape with opening by
// distance, opening-first order, close, hold, open, tracker loss.
#include "firmware/interaction.hpp"

#include <gtest/gtest.h>

#include <array>

#include "doubles.hpp"

namespace {

using firmware::HandCommandKind;
using firmware::InteractionState;
using firmware_test::hand_at;
using firmware_test::solution_at;

class InteractionTest : public ::testing::Test {
 protected:
  firmware::InteractionParams params = firmware_test::barrett_test_config().interaction_params();
  firmware::InteractionStateMachine machine{params};
  std::array<double, 4> setpoint{0.0, 0.0, 0.0, 0.0};
  planner::online::SolutionSnapshot snapshot{};
  hal::TimeNs now_ns = 0;

  firmware::InteractionInputs inputs(const planner::Pose& X_ObjectHand) {
    firmware::InteractionInputs in;
    now_ns += 2'000'000;
    in.now_ns = now_ns;
    in.X_ObjectHand = X_ObjectHand;
    in.tracker_ok = true;
    in.snapshot = &snapshot;
    in.setpoint_rad = setpoint;
    return in;
  }
  void add(const planner::online::GraspSolution& solution) {
    snapshot.solutions[snapshot.solution_count++] = solution;
  }
};

TEST_F(InteractionTest, ApproachWithoutSolutionsOpensTheFingersAndKeepsTheSpread) {
  setpoint = {0.7, 1.0, 1.0, 1.0};
  const auto out = machine.step(inputs(hand_at(0, 0, -0.3)));
  EXPECT_EQ(machine.state(), InteractionState::approach);
  ASSERT_EQ(out.command.kind, HandCommandKind::position);
  EXPECT_DOUBLE_EQ(out.command.targets_rad[0], 0.7);  // spread stays
  for (std::size_t dof = 1; dof < 4; ++dof) {
    EXPECT_DOUBLE_EQ(out.command.targets_rad[dof], 0.0);
  }
}

TEST_F(InteractionTest, PreShapeOpensByTheReferenceFractionOfDistanceOver200mm) {
  add(solution_at(5, 0, 0, 0, 0.2, {0.5, 1.2, 1.0, 0.8}));
  setpoint = {0.5, 0.0, 0.0, 0.0};  // spread already there: fingers move now
  const auto out = machine.step(inputs(hand_at(0, 0, -0.050)));  // 50 mm: open by 1/4
  EXPECT_EQ(machine.state(), InteractionState::preshape);
  ASSERT_TRUE(out.selection.has_value());
  EXPECT_EQ(out.selection->solution_id, 5U);
  EXPECT_NEAR(out.command.targets_rad[1], 0.75 * 1.2, 1e-12);
  EXPECT_NEAR(out.command.targets_rad[2], 0.75 * 1.0, 1e-12);
  EXPECT_NEAR(out.command.targets_rad[3], 0.75 * 0.8, 1e-12);

  const auto nearer = machine.step(inputs(hand_at(0, 0, -0.010)));  // 10 mm: 1/20 open
  EXPECT_NEAR(nearer.command.targets_rad[1], 0.95 * 1.2, 1e-12);
}

TEST_F(InteractionTest, PreShapeStaysFullyOpenBeyond200mm) {
  add(solution_at(5, 0, 0, 0, 0.2, {0.5, 1.2, 1.0, 0.8}));
  setpoint = {0.5, 0.0, 0.0, 0.0};
  const auto out = machine.step(inputs(hand_at(0, 0, -0.300)));
  EXPECT_EQ(machine.state(), InteractionState::preshape);
  EXPECT_DOUBLE_EQ(out.command.targets_rad[1], 0.0);
}

TEST_F(InteractionTest, SpreadMovesBeforeFingersCloseAndOpeningFingersMoveFirst) {
  add(solution_at(5, 0, 0, 0, 0.2, {0.5, 1.2, 0.2, 0.8}));
  // Fingers 1 and 3 must close, finger 2 must open, the spread must turn.
  setpoint = {0.0, 0.5, 0.6, 0.5};
  auto out = machine.step(inputs(hand_at(0, 0, 0)));
  EXPECT_DOUBLE_EQ(out.command.targets_rad[0], 0.0);  // spread waits
  EXPECT_DOUBLE_EQ(out.command.targets_rad[1], 0.5);  // closing finger waits
  EXPECT_DOUBLE_EQ(out.command.targets_rad[2], 0.2);  // opening finger goes
  EXPECT_DOUBLE_EQ(out.command.targets_rad[3], 0.5);

  setpoint = {0.0, 0.5, 0.2, 0.5};  // finger 2 arrived
  out = machine.step(inputs(hand_at(0, 0, 0)));
  EXPECT_DOUBLE_EQ(out.command.targets_rad[0], 0.5);  // now the spread
  EXPECT_DOUBLE_EQ(out.command.targets_rad[1], 0.5);
  EXPECT_DOUBLE_EQ(out.command.targets_rad[3], 0.5);

  setpoint = {0.5, 0.5, 0.2, 0.5};  // spread arrived
  out = machine.step(inputs(hand_at(0, 0, 0)));
  EXPECT_DOUBLE_EQ(out.command.targets_rad[1], 1.2);  // finally the closing fingers
  EXPECT_DOUBLE_EQ(out.command.targets_rad[3], 0.8);
}

TEST_F(InteractionTest, FarSolutionIsDroppedAndTheHandReturnsToApproach) {
  add(solution_at(5, 0, 0, 0, 0.2, {0.5, 1.2, 1.0, 0.8}));
  machine.step(inputs(hand_at(0, 0, -0.1)));
  EXPECT_EQ(machine.state(), InteractionState::preshape);
  const auto out = machine.step(inputs(hand_at(0.070, 0, -0.1)));  // 70 mm sideways
  EXPECT_EQ(machine.state(), InteractionState::approach);
  EXPECT_FALSE(out.selection.has_value());
}

TEST_F(InteractionTest, CloseIsSentInTheCycleItIsRequestedThenHoldsWhenTheHandStops) {
  add(solution_at(5, 0, 0, 0, 0.2, {0.5, 1.2, 1.0, 0.8}));
  machine.step(inputs(hand_at(0, 0, -0.01)));
  auto in = inputs(hand_at(0, 0, -0.01));
  in.close_requested = true;
  auto out = machine.step(in);
  EXPECT_EQ(machine.state(), InteractionState::closing);
  ASSERT_EQ(out.command.kind, HandCommandKind::close);
  EXPECT_DOUBLE_EQ(out.command.torque_nm, params.close_torque_nm);

  in = inputs(hand_at(0, 0, -0.01));
  in.hand_moving = true;
  out = machine.step(in);
  EXPECT_EQ(out.command.kind, HandCommandKind::none);  // the hand closes by itself
  EXPECT_EQ(machine.state(), InteractionState::closing);

  now_ns += 200'000'000;  // past the settle time, and the hand has stopped
  out = machine.step(inputs(hand_at(0, 0, -0.01)));
  EXPECT_EQ(machine.state(), InteractionState::holding);
  EXPECT_EQ(out.command.kind, HandCommandKind::hold);
  out = machine.step(inputs(hand_at(0, 0, -0.01)));
  EXPECT_EQ(out.command.kind, HandCommandKind::none);
}

TEST_F(InteractionTest, ClosingEndsAtTheTimeoutEvenIfTheHandStillReportsMotion) {
  auto in = inputs(hand_at(0, 0, -0.01));
  in.close_requested = true;
  machine.step(in);
  now_ns += 3'100'000'000;
  in = inputs(hand_at(0, 0, -0.01));
  in.hand_moving = true;
  EXPECT_EQ(machine.step(in).command.kind, HandCommandKind::hold);
}

TEST_F(InteractionTest, OpenReturnsToApproachAndWaitsForTheWristToMoveBeforePreShaping) {
  add(solution_at(5, 0, 0, 0, 0.2, {0.5, 1.2, 1.0, 0.8}));
  auto in = inputs(hand_at(0, 0, -0.01));
  in.close_requested = true;
  machine.step(in);
  setpoint = {0.5, 1.7, 1.5, 1.3};  // where the close left the fingers
  in = inputs(hand_at(0, 0, -0.01));
  in.open_requested = true;
  auto out = machine.step(in);
  EXPECT_EQ(machine.state(), InteractionState::approach);
  ASSERT_EQ(out.command.kind, HandCommandKind::position);
  EXPECT_DOUBLE_EQ(out.command.targets_rad[1], 0.0);

  out = machine.step(inputs(hand_at(0, 0, -0.02)));  // 10 mm: not far enough
  EXPECT_EQ(machine.state(), InteractionState::approach);
  out = machine.step(inputs(hand_at(0, 0, -0.07)));  // 60 mm from where it opened
  EXPECT_EQ(machine.state(), InteractionState::preshape);
}

TEST_F(InteractionTest, TrackerLossHoldsThePostureAndRefusesToClose) {
  add(solution_at(5, 0, 0, 0, 0.2, {0.5, 1.2, 1.0, 0.8}));
  setpoint = {0.3, 0.4, 0.5, 0.6};
  auto in = inputs(hand_at(0, 0, -0.01));
  in.tracker_ok = false;
  in.close_requested = true;
  const auto out = machine.step(in);
  EXPECT_TRUE(out.close_refused);
  EXPECT_NE(machine.state(), InteractionState::closing);
  ASSERT_EQ(out.command.kind, HandCommandKind::position);
  for (std::size_t dof = 0; dof < 4; ++dof) {
    EXPECT_DOUBLE_EQ(out.command.targets_rad[dof], setpoint[dof]);
  }
}

TEST_F(InteractionTest, CloseWorksWithoutAnySolution) {
  auto in = inputs(hand_at(0, 0, -0.3));
  in.close_requested = true;
  EXPECT_EQ(machine.step(in).command.kind, HandCommandKind::close);
}

}  // namespace
