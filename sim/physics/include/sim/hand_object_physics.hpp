// Hand/object physics for the simulated Barrett hand: the hand's links are
// placed by the model's FK at the emulator's joint angles and the simulated
// wrist pose, the object (with its support obstacles) is an ODE trimesh, and
// a finger link touching it stops that link (FingerContactHook: the inner
// link held -> the TorqueSwitch breaks away and the fingertip keeps closing;
// the fingertip held -> the motor stalls). Also answers which DOF posture the
// emulated hand is in, in model terms, for the lift test and the scene export.
// Construct and use on one thread, inside a models::OdeThreadScope.
#pragma once

#include <array>
#include <cstddef>
#include <vector>

#include "planner/core/pose.hpp"
#include "planner/models/collision_world.hpp"
#include "planner/models/hand_model.hpp"
#include "planner/models/object_model.hpp"
#include "sim/barrett_hand_emulator.hpp"
#include "sim/puck_joint_model.hpp"

namespace sim {

// The emulated hand's posture in model DOFs (spread, f1, f2, f3): the DOF of
// a finger is its motor position over the inner-link ratio, so after
// breakaway it runs ahead of the frozen inner link (breakaway_at_rad).
struct BarrettPosture {
  std::array<double, 4> dofs_rad{};
  std::array<double, 4> breakaway_at_rad{};  // NaN while engaged
};

BarrettPosture barrett_posture(const BarrettHandEmulator& emulator) noexcept;

class HandObjectPhysics final : public FingerContactHook {
 public:
  // The hand must be the Barrett model (dofs spread, f1, f2, f3 whose first
  // coupled joint is the proximal one). Throws std::invalid_argument if not.
  HandObjectPhysics(const planner::models::HandModel& hand,
                    const planner::models::ObjectModel& object);

  // The simulated (true) hand pose, set by the runner before devices step.
  void set_hand_pose(const planner::Pose& X_ObjectHand) noexcept { X_ObjectHand_ = X_ObjectHand; }
  void set_spread_rad(double spread_rad) noexcept { spread_rad_ = spread_rad; }

  // \note allocation-free (ODE queries after construction allocate nothing)
  FingerContact finger_contact(std::size_t finger_index,
                               const FingerLinkAngles& angles) noexcept override;

  std::uint64_t contact_queries() const noexcept { return queries_; }
  std::uint64_t finger_contacts() const noexcept { return contacts_; }
  // Queries answered from the last one's result (nothing had moved).
  std::uint64_t repeated_queries() const noexcept { return repeated_; }

 private:
  struct FingerLinks {
    int proximal_joint = -1;
    int distal_joint = -1;
    planner::models::LinkMask proximal_links = 0;  // links the proximal joint moves, not the distal
    planner::models::LinkMask distal_links = 0;
  };

  const planner::models::HandModel& hand_;
  planner::models::CollisionWorld world_;
  std::array<FingerLinks, 3> fingers_{};
  planner::Pose X_ObjectHand_ = planner::Pose::Identity();
  double spread_rad_ = 0.0;
  std::vector<double> dofs_;
  std::vector<double> joints_;
  std::vector<planner::Pose> X_ObjectLink_;
  // Each finger's last query: the emulator asks every step, mostly with
  // nothing moved, and under emulation (the HIL's TCG guest) ODE's floating
  // point is costly enough to starve the controller it shares a CPU with.
  struct LastQuery {
    bool valid = false;
    FingerLinkAngles angles;
    planner::Pose X_ObjectHand = planner::Pose::Identity();
    double spread_rad = 0.0;
    FingerContact contact;
  };
  std::array<LastQuery, 3> last_{};
  std::uint64_t queries_ = 0;
  std::uint64_t contacts_ = 0;
  std::uint64_t repeated_ = 0;
};

}  // namespace sim
