// The HIL user's view of handctl: the log lines come from firmware's own
// formatter, so a change of the log's text breaks this test, not the HIL.
#include "sim/controller_log_view.hpp"

#include <gtest/gtest.h>

#include <array>
#include <numbers>
#include <string>

#include "firmware/lifecycle.hpp"
#include "firmware/log_ring.hpp"
#include "planner/core/pose.hpp"

namespace {

using firmware::InteractionState;
using firmware::LifecycleState;
using firmware::LogEvent;

std::string line_of(LogEvent event, double a0 = 0, double a1 = 0, double a2 = 0) {
  const firmware::LogRecord record{12'345'678'901, event, {a0, a1, a2}};
  std::array<char, 256> buffer{};
  const std::size_t length = firmware::format_log_record(record, buffer);
  return "log " + std::string(buffer.data(), length);  // as handctl run prints it
}

void feed_grasp(sim::ControllerLogView& view, double id, std::size_t dofs) {
  view.read_line(line_of(LogEvent::solution_selected, id, 0.25, 0.1));
  view.read_line(line_of(LogEvent::selected_grasp_position, 0.01, -0.02, 0.15));
  view.read_line(line_of(LogEvent::selected_grasp_rotation, 0.0, 0.0, std::numbers::pi / 2));
  for (std::size_t dof = 0; dof < dofs; ++dof) {
    view.read_line(line_of(LogEvent::selected_grasp_dof, static_cast<double>(dof),
                           0.1 * static_cast<double>(dof), 1.0 + static_cast<double>(dof)));
  }
}

TEST(ControllerLogView, FollowsArmingAndTheInteractionState) {
  sim::ControllerLogView view(4);
  EXPECT_FALSE(view.armed());
  view.read_line("handctl run: planner ready in 20.5 s");  // not a log record: ignored
  view.read_line(line_of(LogEvent::lifecycle_transition,
                         static_cast<double>(LifecycleState::configured),
                         static_cast<double>(LifecycleState::armed), 0));
  EXPECT_TRUE(view.armed());
  view.read_line(line_of(LogEvent::interaction_transition,
                         static_cast<double>(InteractionState::approach),
                         static_cast<double>(InteractionState::preshape), 7));
  EXPECT_EQ(view.state(), InteractionState::preshape);
  view.read_line(line_of(LogEvent::lifecycle_transition, static_cast<double>(LifecycleState::armed),
                         static_cast<double>(LifecycleState::fault), 0));
  EXPECT_FALSE(view.armed());
  EXPECT_TRUE(view.ever_armed());
  EXPECT_EQ(view.malformed_records(), 0U);
}

TEST(ControllerLogView, ReadsTheSelectedGraspsPoseAndPostures) {
  sim::ControllerLogView view(4);
  feed_grasp(view, 7, 4);
  const planner::online::GraspSolution* grasp = view.selected();
  ASSERT_NE(grasp, nullptr);
  EXPECT_EQ(grasp->solution_id, 7U);
  EXPECT_EQ(grasp->dof_count, 4U);
  const planner::Pose X_ObjectHand = planner::from_row_major(grasp->X_ObjectHand);
  EXPECT_NEAR((X_ObjectHand.translation() - planner::Vector3(0.01, -0.02, 0.15)).norm(), 0.0, 1e-9);
  // A quarter turn about z: the hand's x axis along the object's y.
  EXPECT_NEAR((X_ObjectHand.linear().col(0) - planner::Vector3::UnitY()).norm(), 0.0, 1e-8);
  EXPECT_NEAR(grasp->pregrasp_dofs_rad[3], 0.3, 1e-9);
  EXPECT_NEAR(grasp->closed_dofs_rad[2], 3.0, 1e-9);
}

TEST(ControllerLogView, KeepsTheShownGraspUntilTheNextIsComplete) {
  sim::ControllerLogView view(4);
  feed_grasp(view, 7, 4);
  feed_grasp(view, 8, 3);  // one DOF record missing so far
  const planner::online::GraspSolution* shown = view.selected();
  ASSERT_NE(shown, nullptr);
  EXPECT_EQ(shown->solution_id, 7U);
  view.read_line(line_of(LogEvent::selected_grasp_dof, 3, 0.3, 4.0));
  shown = view.selected();
  ASSERT_NE(shown, nullptr);
  EXPECT_EQ(shown->solution_id, 8U);
}

TEST(ControllerLogView, CountsRecordsItCannotRead) {
  sim::ControllerLogView view(4);
  view.read_line(line_of(LogEvent::selected_grasp_position, 0, 0, 0));  // no solution_selected
  view.read_line("log 1.0 selected_grasp_rotation 0.1 x 0.2");
  view.read_line("log 1.0 interaction_transition approach -> flying solution=1");
  EXPECT_EQ(view.malformed_records(), 3U);
  EXPECT_EQ(view.selected(), nullptr);
}

}  // namespace
