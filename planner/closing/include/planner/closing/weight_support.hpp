// Can the hand's drives hold the object's weight with the contacts it has?
// Epsilon (grasp_quality.hpp) asks whether unit normal forces resist every
// wrench; it does not ask whether the forces the fingers can actually press
// with, under their joint torque limits, are enough for this object's
// weight, nor whether the lever arms of the contacts about the joints let
// the motors supply them. Measured on the bench's user approaches
// (tests/online/hold_diagnostic, 402 Barrett grasps), the held share rises
// with this margin (0.58 under 0.5, 0.96 above 3) but within an epsilon
// band hardly at all, so it is reported, not used for acceptance.
//
// The static model (point contacts with Coulomb friction, a linearised cone
// of friction_edges edges per contact): for each gravity direction +-x,
// +-y, +-z of the object frame, is there a set of contact forces inside the
// friction cones whose wrench balances `factor` times the object's weight
// (mass = density x mesh volume, acting at the centre of mass) while every
// finger joint's torque stays within its closing torque
// (HandModel::joint_closing_torque_nm)? Palm contacts take any force (the
// palm is held by the arm). Every finger is treated as backdrivable, also
// the Barrett's self-locking worm drives: a locked finger pushes back only
// once the object has moved into it, so the grip the motors hold with is
// the conservative, and the predictive, figure.
//
// Feasibility is solved as a non-negative least-squares problem (cone edge
// weights and torque slacks >= 0); the margin is the largest factor found
// feasible in all six directions, by bisection.
//
// One instance per thread; allocation-free after construction.
#pragma once

#include <cstddef>
#include <span>
#include <vector>

#include "planner/closing/grasp_contacts.hpp"
#include "planner/core/pose.hpp"
#include "planner/models/hand_model.hpp"
#include "planner/models/object_model.hpp"
#include "planner/quality/nonnegative_least_squares.hpp"

namespace planner::closing {

struct WeightSupportConfig {
  double gravity_m_per_s2 = 9.81;
  std::size_t friction_edges = 8;
  // Row scales that make the rows comparable in newtons: torques about the
  // centre of mass over the object's max radius, joint torques over this.
  double joint_lever_scale_m = 0.05;
  // A direction is feasible when the best residual is under this fraction
  // of the load's weight.
  double residual_tolerance = 1e-4;
};

class WeightSupport {
 public:
  // hand and object must outlive this object.
  WeightSupport(const models::HandModel& hand, const models::ObjectModel& object,
                std::size_t max_contacts, const WeightSupportConfig& config = {});

  // Whether factor x the weight is held in all six directions.
  bool supports(std::span<const ContactRecord> contacts, std::span<const Pose> X_ObjectLink,
                double factor) noexcept;
  // The largest factor in [0, max_factor] held in all six directions, to
  // within max_factor / 2^steps (0 when not even a small load is held).
  double margin(std::span<const ContactRecord> contacts, std::span<const Pose> X_ObjectLink,
                double max_factor, int steps = 8) noexcept;

  double object_weight_n() const noexcept { return weight_n_; }

 private:
  // Fills the force, torque and joint rows of the problem for these
  // contacts; false if there are more than max_contacts.
  bool build(std::span<const ContactRecord> contacts, std::span<const Pose> X_ObjectLink) noexcept;
  bool feasible_all_directions(double factor) noexcept;

  const models::HandModel& hand_;
  Vector3 center_of_mass_m_;
  double torque_scale_m_;
  double weight_n_;
  WeightSupportConfig config_;
  std::size_t max_contacts_;
  quality::NonNegativeLeastSquares solver_;
  std::vector<int> joint_row_;  // per hand joint: its first row, -1 if unused
  // The built problem (everything but the load): A in the solver's matrix
  // is rebuilt for every direction from these.
  Eigen::MatrixXd base_;
  std::size_t rows_ = 0;
  std::size_t cols_ = 0;
  std::size_t joint_rows_ = 0;
  Eigen::VectorXd joint_limits_;  // right-hand side of the joint rows (scaled)
};

}  // namespace planner::closing
