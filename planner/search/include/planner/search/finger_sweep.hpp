// A cheap forecast of the stage-2 closing for the stage-1 energy: from a
// placed pre-grasp, every closing DOF steps toward its closing limit (all at
// once, fixed steps) and stops when one of its links first touches the object
// (probes: the link's virtual contacts and collision-box corners on the
// coarse distance field) or reaches into an obstacle (box corners against the
// obstacles' analytic shapes), or at its limit.
//
// Why: the potential quality (potential_quality_energy.hpp) scores the
// pre-grasp's virtual contacts and knows nothing of the table. On level
// approaches it preferred postures whose closing swings a finger into the
// table (42% of the stage-2 closings touched an obstacle, 19% of those
// reached force closure against 60% of the others), so the energy drops
// the contacts of a finger the forecast sees blocked by an obstacle.
//
// Fingers running into each other (their links as inscribed capsules) stop
// as `finger`: closing a nearly closed hand with the object off to one side
// jams the fingers together (14% of the closings, 7% of them force closure).
//
// Not exact (no breakaway, coarse steps, a finger may step past a thin part):
// stage 2 still decides. One instance per thread; sweep()
// allocates nothing.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "planner/core/pose.hpp"
#include "planner/models/hand_model.hpp"
#include "planner/models/object_model.hpp"
#include "planner/models/obstacle_distance_field.hpp"
#include "planner/models/signed_distance_field.hpp"

namespace planner::search {

enum class SweepStop : std::uint8_t {
  not_closing,  // closing velocity 0 (the Barrett spread)
  object,       // a link it drives reached the object first
  obstacle,     // a link it drives reached into an obstacle first
  finger,       // a link it drives ran into another finger's link first
  limit,        // closed to its limit without touching anything
};

struct FingerSweepConfig {
  double step_rad = 0.12;  // DOF travel per step (~1.4 cm at a Barrett fingertip)
  // A probe this close to the object touches it. 0: only a probe the step
  // carried into the object (the coarse field is off by up to half a cell,
  // so a positive margin flags fingers merely passing near the surface).
  double touch_distance_m = 0.0;
};

class FingerSweep {
 public:
  FingerSweep(const models::HandModel& hand, const models::SignedDistanceField& distance_field,
              const models::ObjectModel& object, FingerSweepConfig config = {});

  // True when the object has obstacles: without them every closing DOF
  // stops on the object or at its limit, and callers may skip the sweep.
  bool has_obstacles() const noexcept { return !obstacles_.empty(); }

  // Per DOF, why closing from `dofs` at X_ObjectHand stops. \note
  // allocation-free; at most (range / step_rad + 1) forward kinematics.
  std::span<const SweepStop> sweep(std::span<const double> dofs, const Pose& X_ObjectHand) noexcept;

  // The closing DOF driving a link (-1: none, e.g. the palm).
  int closing_dof_of_link(std::size_t link) const noexcept { return link_dof_[link]; }

 private:
  struct LinkBox {
    std::size_t link = 0;
    std::array<Vector3, 8> corners_Link{};
    Vector3 center_Link = Vector3::Zero();  // every corner lies half_diagonal_m from it
    double half_diagonal_m = 0.0;
    // Inscribed capsule along the box's longest edge, for finger-finger tests.
    Vector3 axis_start_Link = Vector3::Zero();
    Vector3 axis_end_Link = Vector3::Zero();
    double radius_m = 0.0;
  };

  // Marks every still-closing DOF whose links touch something at X_ObjectLink_.
  void check_contacts() noexcept;

  const models::HandModel& hand_;
  const models::SignedDistanceField& distance_field_;
  FingerSweepConfig config_;
  models::ObstacleDistanceField obstacles_;
  std::vector<LinkBox> boxes_;  // collision boxes of the links a closing DOF drives
  std::vector<std::pair<Vector3, Vector3>> axes_Object_;  // per box, this step
  std::vector<int> link_dof_;
  std::vector<std::size_t> contact_link_;  // virtual contact -> link

  std::vector<double> dofs_;
  // Joint values of this step and the last: each step recomputes only the
  // links that moved (HandModel::update_kinematics_joints).
  std::vector<double> joints_;
  std::vector<double> previous_joints_;
  std::vector<std::uint8_t> moved_links_;
  std::vector<Pose> X_ObjectLink_;
  std::vector<SweepStop> stops_;
  std::vector<std::uint8_t> closing_;
};

}  // namespace planner::search
