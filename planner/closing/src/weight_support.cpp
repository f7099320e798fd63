// Torque-limited weight support of a grasp (see weight_support.hpp).
#include "planner/closing/weight_support.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace planner::closing {

namespace {

Eigen::Index idx(std::size_t i) {
  return static_cast<Eigen::Index>(i);
}

}  // namespace

WeightSupport::WeightSupport(const models::HandModel& hand, const models::ObjectModel& object,
                             std::size_t max_contacts, const WeightSupportConfig& config)
    : hand_(hand),
      center_of_mass_m_(object.mass.center_of_mass_m),
      torque_scale_m_(std::max(object.max_radius_m, 1e-3)),
      weight_n_(object.mass_kg() * config.gravity_m_per_s2),
      config_(config),
      max_contacts_(max_contacts),
      solver_(6 + 2 * hand.joint_count(),
              max_contacts * config.friction_edges + 2 * hand.joint_count()),
      joint_row_(hand.joint_count(), -1),
      base_(Eigen::MatrixXd::Zero(
          idx(6 + 2 * hand.joint_count()),
          idx(max_contacts * config.friction_edges + 2 * hand.joint_count()))),
      joint_limits_(Eigen::VectorXd::Zero(idx(2 * hand.joint_count()))) {}

bool WeightSupport::build(std::span<const ContactRecord> contacts,
                          std::span<const Pose> X_ObjectLink) noexcept {
  if (contacts.size() > max_contacts_) {
    return false;
  }
  const auto& links = hand_.links();
  const auto& joints = hand_.joints();
  std::fill(joint_row_.begin(), joint_row_.end(), -1);
  // Which joints carry a contact's load: the movable joints between each
  // contacted link and the palm, with a torque limit (a joint with none is
  // taken as rigid: no row).
  joint_rows_ = 0;
  for (const ContactRecord& contact : contacts) {
    for (int link = contact.link; link >= 0;
         link = links[static_cast<std::size_t>(link)].parent_link) {
      const int joint = links[static_cast<std::size_t>(link)].joint;
      if (joint < 0 || joint_row_[static_cast<std::size_t>(joint)] >= 0) {
        continue;
      }
      const double limit_nm = hand_.joint_closing_torque_nm(static_cast<std::size_t>(joint));
      if (!(limit_nm > 0.0)) {
        continue;
      }
      joint_row_[static_cast<std::size_t>(joint)] = static_cast<int>(6 + joint_rows_);
      joint_limits_(idx(joint_rows_)) = limit_nm / config_.joint_lever_scale_m;
      joint_limits_(idx(joint_rows_ + 1)) = limit_nm / config_.joint_lever_scale_m;
      joint_rows_ += 2;
    }
  }
  rows_ = 6 + joint_rows_;
  const std::size_t edge_cols = contacts.size() * config_.friction_edges;
  cols_ = edge_cols + joint_rows_;  // one slack per joint row
  base_.topLeftCorner(idx(rows_), idx(cols_)).setZero();
  std::size_t col = 0;
  for (const ContactRecord& contact : contacts) {
    const Vector3 normal = contact.normal.normalized();
    const Vector3 t1 = normal.unitOrthogonal();
    const Vector3 t2 = normal.cross(t1);
    const Vector3 arm = contact.position_m - center_of_mass_m_;
    for (std::size_t k = 0; k < config_.friction_edges; ++k) {
      const double angle = 2.0 * std::numbers::pi * static_cast<double>(k) /
                           static_cast<double>(config_.friction_edges);
      const Vector3 force =
          normal + contact.friction * (std::cos(angle) * t1 + std::sin(angle) * t2);
      base_.block<3, 1>(0, idx(col)) = force;
      base_.block<3, 1>(3, idx(col)) = arm.cross(force) / torque_scale_m_;
      for (int link = contact.link; link >= 0;
           link = links[static_cast<std::size_t>(link)].parent_link) {
        const int joint = links[static_cast<std::size_t>(link)].joint;
        if (joint < 0) {
          continue;
        }
        const int row = joint_row_[static_cast<std::size_t>(joint)];
        if (row < 0) {
          continue;
        }
        // The joint frame is the child link's frame (hand_model.hpp).
        const Pose& X_ObjectJoint = X_ObjectLink[static_cast<std::size_t>(link)];
        const Vector3 axis = X_ObjectJoint.linear() * joints[static_cast<std::size_t>(joint)].axis;
        const double torque_nm =
            joints[static_cast<std::size_t>(joint)].type == models::Joint::Type::revolute
                ? axis.dot((contact.position_m - X_ObjectJoint.translation()).cross(force))
                : axis.dot(force);
        const double scaled = torque_nm / config_.joint_lever_scale_m;
        base_(row, idx(col)) = scaled;
        base_(row + 1, idx(col)) = -scaled;
      }
      ++col;
    }
  }
  for (std::size_t r = 0; r < joint_rows_; ++r) {
    base_(idx(6 + r), idx(edge_cols + r)) = 1.0;  // slack
  }
  return true;
}

bool WeightSupport::feasible_all_directions(double factor) noexcept {
  const double load_n = factor * weight_n_;
  if (cols_ == 0) {
    return !(load_n > 0.0);
  }
  for (int direction = 0; direction < 6; ++direction) {
    solver_.matrix().topLeftCorner(idx(rows_), idx(cols_)) =
        base_.topLeftCorner(idx(rows_), idx(cols_));
    Eigen::VectorXd& b = solver_.rhs();
    b.head(6).setZero();
    // Gravity along the direction pulls the object: the contacts push back.
    b(direction / 2) = direction % 2 == 0 ? -load_n : load_n;
    b.segment(6, idx(joint_rows_)) = joint_limits_.head(idx(joint_rows_));
    const double residual = solver_.solve(rows_, cols_);
    if (residual > config_.residual_tolerance * std::max(load_n, 1e-9)) {
      return false;
    }
  }
  return true;
}

bool WeightSupport::supports(std::span<const ContactRecord> contacts,
                             std::span<const Pose> X_ObjectLink, double factor) noexcept {
  return build(contacts, X_ObjectLink) && feasible_all_directions(factor);
}

double WeightSupport::margin(std::span<const ContactRecord> contacts,
                             std::span<const Pose> X_ObjectLink, double max_factor,
                             int steps) noexcept {
  if (!build(contacts, X_ObjectLink)) {
    return 0.0;
  }
  if (feasible_all_directions(max_factor)) {
    return max_factor;
  }
  double low = 0.0;
  double high = max_factor;
  for (int step = 0; step < steps; ++step) {
    const double middle = 0.5 * (low + high);
    if (feasible_all_directions(middle)) {
      low = middle;
    } else {
      high = middle;
    }
  }
  return low;
}

}  // namespace planner::closing
