// Shared set-up for the closing tests: the Barrett hand, an object with its
// distance fields, and a GraspCheck on the test thread.
#pragma once

#include <memory>
#include <string>

#include "planner/closing/grasp_check.hpp"
#include "planner/models/hand_loader.hpp"
#include "planner/models/object_model.hpp"
#include "planner/models/ode_thread.hpp"
#include "planner/models/primitives.hpp"

namespace closing_test {

using planner::Matrix3;
using planner::Pose;
using planner::Vector3;

// The Barrett approaching along object -x (palm facing +x side of the
// object), fingers closing in the object's xy plane, hand x along object z.
inline Pose barrett_facing_minus_x(const Vector3& p_ObjectHand) {
  Pose X_ObjectHand = Pose::Identity();
  Matrix3 R_ObjectHand;
  R_ObjectHand.col(0) = Vector3::UnitZ();
  R_ObjectHand.col(1) = Vector3::UnitY();
  R_ObjectHand.col(2) = -Vector3::UnitX();
  X_ObjectHand.linear() = R_ObjectHand;
  X_ObjectHand.translation() = p_ObjectHand;
  return X_ObjectHand;
}

// Distance from the Barrett hand origin to its palm face along the approach.
inline constexpr double kBarrettPalmOffset_m = 0.0835;

struct ClosingRig {
  // field_cell_size_m: the distance fields' cell (a coarser one keeps a
  // metre-sized object's grids small).
  ClosingRig(planner::models::ObjectModel object_model,
             planner::closing::GraspCheckConfig check_config = {},
             double field_cell_size_m = planner::models::SdfOptions{}.cell_size_m)
      : hand(planner::models::load_hand("barrett")),
        object(std::move(object_model)),
        exact(object.mesh, planner::models::SdfOptions{.cell_size_m = field_cell_size_m}),
        field(object, exact,
              planner::closing::ClearanceFieldOptions{.cell_size_m = field_cell_size_m}),
        samples(hand, check_config.closing.sample_spacing_m),
        config(check_config),
        check(std::make_unique<planner::closing::GraspCheck>(hand, object, field, samples, config,
                                                             nullptr)) {}

  planner::models::OdeThreadScope ode;
  planner::models::HandModel hand;
  planner::models::ObjectModel object;
  planner::models::SignedDistanceField exact;
  planner::closing::ClearanceField field;
  planner::closing::LinkSurfaceSamples samples;
  planner::closing::GraspCheckConfig config;
  std::unique_ptr<planner::closing::GraspCheck> check;

  int link(const std::string& name) const { return hand.link_index(name); }
  // Smallest exact distance from the link's surface samples to the object.
  double link_gap_m(int link_index) const {
    double nearest = 1e9;
    const Pose& X_ObjectLink = check->link_poses()[static_cast<std::size_t>(link_index)];
    for (const Vector3& p_Link : samples.link(static_cast<std::size_t>(link_index)).points_Link) {
      nearest = std::min(nearest, exact.distance(X_ObjectLink * p_Link));
    }
    return nearest;
  }
};

}  // namespace closing_test
