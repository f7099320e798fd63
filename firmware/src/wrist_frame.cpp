// Hand pose in the object frame, from the tracked wrist.
#include "firmware/wrist_frame.hpp"

namespace firmware {

planner::Pose tracker_sensor_pose(const hal::WristSample& sample) noexcept {
  planner::Pose X_TrackerSensor = planner::Pose::Identity();
  for (int row = 0; row < 3; ++row) {
    for (int column = 0; column < 3; ++column) {
      X_TrackerSensor.matrix()(row, column) =
          sample.rotation[static_cast<std::size_t>(row) * 3 + static_cast<std::size_t>(column)];
    }
    X_TrackerSensor.matrix()(row, 3) = sample.position_m[static_cast<std::size_t>(row)];
  }
  return X_TrackerSensor;
}

WristFrame::WristFrame(const MountingTransforms& mounting) noexcept
    : X_ObjectTracker_(mounting.X_WorldObject.inverse() * mounting.X_WorldTracker),
      X_SensorHand_(mounting.X_SensorWrist * mounting.X_WristHand) {}

planner::Pose WristFrame::object_hand(const hal::WristSample& sample) const noexcept {
  return X_ObjectTracker_ * tracker_sensor_pose(sample) * X_SensorHand_;
}

}  // namespace firmware
