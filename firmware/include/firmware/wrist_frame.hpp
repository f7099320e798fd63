// The user's hand pose in the object frame, from a tracker sample and the
// fixed mounting transforms of the configuration:
//   X_ObjectHand = X_WorldObject^-1 * X_WorldTracker * X_TrackerSensor
//                  * X_SensorWrist * X_WristHand
// The hand frame is the planner's (its +z is the approach direction, as for
// GraspIt!'s Barrett model), X_WristHand from the tracked wrist. This is the
// only place X_WristHand is applied: the planner gets the hand pose.
#pragma once

#include "hal/wrist_sample.hpp"
#include "planner/core/pose.hpp"

namespace firmware {

struct MountingTransforms {
  planner::Pose X_WorldObject = planner::Pose::Identity();
  planner::Pose X_WorldTracker = planner::Pose::Identity();
  planner::Pose X_SensorWrist = planner::Pose::Identity();
  planner::Pose X_WristHand = planner::Pose::Identity();
};

// X_TrackerSensor of a sample (row-major rotation, position in metres).
// \note real-time safe (fixed-size Eigen, no allocation)
planner::Pose tracker_sensor_pose(const hal::WristSample& sample) noexcept;

class WristFrame {
 public:
  explicit WristFrame(const MountingTransforms& mounting) noexcept;

  // \note real-time safe
  planner::Pose object_hand(const hal::WristSample& sample) const noexcept;

 private:
  // Folded once: X_WorldObject^-1 * X_WorldTracker and X_SensorWrist * X_WristHand.
  planner::Pose X_ObjectTracker_;
  planner::Pose X_SensorHand_;
};

}  // namespace firmware
