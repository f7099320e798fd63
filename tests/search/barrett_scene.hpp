// A Barrett hand over an object, for the stage-1 tests and benchmarks:
// palm facing down onto the object along -z of the object frame.
#pragma once

#include <numbers>

#include "planner/models/hand_loader.hpp"
#include "planner/models/object_model.hpp"
#include "planner/models/signed_distance_field.hpp"
#include "planner/search/posed_hand.hpp"

namespace search_test {

using planner::Pose;
using planner::Vector3;

// The hand frame such that the palm surface centre (hand z = 83.5 mm) is at
// p_Object and the approach direction (hand +z) is `down` rotated about the
// object x axis by tilt_rad (0 = straight down).
inline Pose hand_facing_down(const Vector3& palm_point_Object, double tilt_rad = 0.0) {
  Pose X_ObjectHand = Pose::Identity();
  X_ObjectHand.linear() = (Eigen::AngleAxisd(tilt_rad, Vector3::UnitX()) *
                           Eigen::AngleAxisd(std::numbers::pi, Vector3::UnitX()))
                              .toRotationMatrix();
  X_ObjectHand.translation() = palm_point_Object - X_ObjectHand.linear() * Vector3(0, 0, 0.0835);
  return X_ObjectHand;
}

}  // namespace search_test
