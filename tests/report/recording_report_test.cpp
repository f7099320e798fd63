// The session reports' common data from a recording: frames, poses and the
// executed grasp's contacts, on a thread that never set ODE up (handctl's
// control thread: the first HIL run with --html aborted in dCollide).
#include "firmware/recording_report.hpp"

#include <gtest/gtest.h>

#include <memory>

#include "planner/models/hand_loader.hpp"
#include "planner/models/object_set.hpp"
#include "planner/models/ode_thread.hpp"

namespace {

TEST(RecordingReport, HoldsEveryFrameAndTheExecutedGraspWithoutOdeSetUpByTheCaller) {
  const planner::models::HandModel hand = planner::models::load_hand("barrett");
  const planner::models::ObjectModel object = planner::models::load_object_by_name_or_path("mug");
  auto recording = std::make_unique<firmware::SessionRecording>(1.0);
  firmware::HandPosture open;
  open.dof_count = hand.dof_count();
  firmware::HandPosture closed = open;
  for (std::size_t d = 1; d < closed.dof_count; ++d) {
    closed.dofs_rad[d] = 1.2;  // the fingers closed about the palm's axis
  }
  const planner::online::SolutionSnapshot none{};
  firmware::ControlTelemetry telemetry{};
  const planner::Pose X_ObjectHand(Eigen::Translation3d(0.0, 0.0, 0.25));
  for (int i = 0; i < 10; ++i) {
    telemetry.interaction =
        i < 5 ? firmware::InteractionState::approach : firmware::InteractionState::holding;
    recording->sample(0.02 * i, X_ObjectHand, i < 5 ? open : closed, open, telemetry,
                      firmware::LifecycleState::armed, none, 0, 0);
  }
  recording->note_executed(X_ObjectHand, closed);

  ASSERT_EQ(planner::models::OdeThreadScope::depth_on_this_thread(), 0);
  const nlohmann::json data = firmware::recording_report_json(*recording, hand, object, false);
  EXPECT_EQ(data["replay"]["t"].size(), 10U);
  EXPECT_EQ(data["replay"]["links"].size(), 10U * 7U * hand.link_count());
  ASSERT_TRUE(data.contains("grasp"));
  EXPECT_TRUE(data["grasp"]["contacts"].is_array());
  EXPECT_EQ(data["plots"]["dofs_measured_rad"].size(), hand.dof_count());
  EXPECT_EQ(data["plots"]["dofs_measured_rad"][1][9], 1.2);
  EXPECT_EQ(planner::models::OdeThreadScope::depth_on_this_thread(), 0);
}

TEST(RecordingReport, AnEmptyRecordingIsAnError) {
  const planner::models::HandModel hand = planner::models::load_hand("barrett");
  const planner::models::ObjectModel object = planner::models::load_object_by_name_or_path("mug");
  const auto recording = std::make_unique<firmware::SessionRecording>(1.0);
  EXPECT_THROW((void)firmware::recording_report_json(*recording, hand, object, false),
               std::runtime_error);
}

}  // namespace
