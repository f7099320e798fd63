// Forecast of where each closing DOF stops (see finger_sweep.hpp).
#include "planner/search/finger_sweep.hpp"

#include <algorithm>
#include <cmath>

namespace planner::search {

namespace {

// Closest distance between segments [a0, a1] and [b0, b1] (clamped
// parameters; Ericson, Real-Time Collision Detection 5.1.9).
double segment_distance(const Vector3& a0, const Vector3& a1, const Vector3& b0,
                        const Vector3& b1) noexcept {
  const Vector3 u = a1 - a0;
  const Vector3 v = b1 - b0;
  const Vector3 w = a0 - b0;
  const double a = u.squaredNorm();
  const double b = u.dot(v);
  const double c = v.squaredNorm();
  const double d = u.dot(w);
  const double e = v.dot(w);
  const double denominator = a * c - b * b;
  double s = denominator > 1e-12 ? std::clamp((b * e - c * d) / denominator, 0.0, 1.0) : 0.0;
  double t = c > 1e-12 ? std::clamp((b * s + e) / c, 0.0, 1.0) : 0.0;
  s = a > 1e-12 ? std::clamp((b * t - d) / a, 0.0, 1.0) : 0.0;
  return (a0 + s * u - (b0 + t * v)).norm();
}

}  // namespace

FingerSweep::FingerSweep(const models::HandModel& hand,
                         const models::SignedDistanceField& distance_field,
                         const models::ObjectModel& object, FingerSweepConfig config)
    : hand_(hand),
      distance_field_(distance_field),
      config_(config),
      obstacles_(object.obstacles),
      link_dof_(hand.link_count(), -1),
      dofs_(hand.dof_count(), 0.0),
      joints_(hand.joint_count(), 0.0),
      previous_joints_(hand.joint_count(), 0.0),
      moved_links_(hand.link_count(), 0),
      X_ObjectLink_(hand.link_count(), Pose::Identity()),
      stops_(hand.dof_count(), SweepStop::not_closing),
      closing_(hand.dof_count(), 0) {
  for (std::size_t d = 0; d < hand.dof_count(); ++d) {
    const models::Dof& dof = hand.dofs()[d];
    if (dof.closing_velocity_per_s == 0.0) {
      continue;
    }
    for (const models::JointCoupling& coupling : dof.joints) {
      for (std::size_t j = 0; j < hand.joint_count(); ++j) {
        const models::Joint& joint = hand.joints()[j];
        const bool driven =
            static_cast<int>(j) == coupling.joint || joint.mimic_of == coupling.joint;
        if (driven && joint.child_link >= 0) {
          link_dof_[static_cast<std::size_t>(joint.child_link)] = static_cast<int>(d);
        }
      }
    }
  }
  for (std::size_t link = 0; link < hand.link_count(); ++link) {
    if (link_dof_[link] < 0) {
      continue;
    }
    for (const models::CollisionShape& shape : hand.links()[link].shapes) {
      if (shape.type != models::CollisionShape::Type::box) {
        continue;  // the hands we model use boxes; other shapes are probed by their contacts only
      }
      LinkBox box{link, {}};
      box.center_Link = shape.X_LinkShape.translation();
      box.half_diagonal_m = 0.5 * shape.box_size_m.norm();
      for (std::size_t c = 0; c < 8; ++c) {
        const Vector3 sign((c & 1) != 0 ? 1.0 : -1.0, (c & 2) != 0 ? 1.0 : -1.0,
                           (c & 4) != 0 ? 1.0 : -1.0);
        box.corners_Link[c] = shape.X_LinkShape * (0.5 * shape.box_size_m.cwiseProduct(sign));
      }
      // Capsule: the longest edge's centre line, shortened by the radius at
      // each end, radius half the shortest edge.
      Eigen::Index longest = 0;
      shape.box_size_m.maxCoeff(&longest);
      box.radius_m = 0.5 * shape.box_size_m.minCoeff();
      Vector3 half_axis = Vector3::Zero();
      half_axis[longest] = std::max(0.5 * shape.box_size_m[longest] - box.radius_m, 0.0);
      box.axis_start_Link = shape.X_LinkShape * (-half_axis);
      box.axis_end_Link = shape.X_LinkShape * half_axis;
      boxes_.push_back(box);
    }
  }
  axes_Object_.resize(boxes_.size());
  for (const models::VirtualContact& contact : hand.virtual_contacts()) {
    contact_link_.push_back(static_cast<std::size_t>(std::max(contact.link, 0)));
  }
}

void FingerSweep::check_contacts() noexcept {
  // Only the contacts of still-closing DOFs, positions only (the same
  // product as HandModel::virtual_contact_points).
  const std::span<const models::VirtualContact> contacts = hand_.virtual_contacts();
  for (std::size_t i = 0; i < contacts.size(); ++i) {
    const int d = link_dof_[contact_link_[i]];
    if (d >= 0 && closing_[static_cast<std::size_t>(d)] != 0 &&
        distance_field_.coarse_distance(X_ObjectLink_[contact_link_[i]] * contacts[i].position_m) <
            config_.touch_distance_m) {
      closing_[static_cast<std::size_t>(d)] = 0;
      stops_[static_cast<std::size_t>(d)] = SweepStop::object;
    }
  }
  for (std::size_t i = 0; i < boxes_.size(); ++i) {
    const Pose& X_ObjectBoxLink = X_ObjectLink_[boxes_[i].link];
    axes_Object_[i] = {X_ObjectBoxLink * boxes_[i].axis_start_Link,
                       X_ObjectBoxLink * boxes_[i].axis_end_Link};
  }
  for (std::size_t i = 0; i < boxes_.size(); ++i) {
    const auto d = static_cast<std::size_t>(link_dof_[boxes_[i].link]);
    for (std::size_t j = i + 1; j < boxes_.size(); ++j) {
      const auto e = static_cast<std::size_t>(link_dof_[boxes_[j].link]);
      if (e == d || (closing_[d] == 0 && closing_[e] == 0)) {
        continue;
      }
      if (segment_distance(axes_Object_[i].first, axes_Object_[i].second, axes_Object_[j].first,
                           axes_Object_[j].second) < boxes_[i].radius_m + boxes_[j].radius_m) {
        for (const std::size_t stopped : {d, e}) {
          if (closing_[stopped] != 0) {
            closing_[stopped] = 0;
            stops_[stopped] = SweepStop::finger;
          }
        }
      }
    }
  }
  for (const LinkBox& box : boxes_) {
    const auto d = static_cast<std::size_t>(link_dof_[box.link]);
    if (closing_[d] == 0) {
      continue;
    }
    const Pose& X_ObjectBoxLink = X_ObjectLink_[box.link];
    // The obstacle distance is 1-Lipschitz, so a centre farther out than the
    // half diagonal (plus 1 nm for rounding) clears all eight corners: their
    // obstacle test is skipped without changing the verdict.
    const bool near_obstacle =
        obstacles_.signed_distance(X_ObjectBoxLink * box.center_Link) <= box.half_diagonal_m + 1e-9;
    for (const Vector3& corner_Link : box.corners_Link) {
      const Vector3 corner_Object = X_ObjectBoxLink * corner_Link;
      if (near_obstacle && obstacles_.contains(corner_Object)) {
        closing_[d] = 0;
        stops_[d] = SweepStop::obstacle;
        break;
      }
      if (distance_field_.coarse_distance(corner_Object) < config_.touch_distance_m) {
        closing_[d] = 0;
        stops_[d] = SweepStop::object;
        break;
      }
    }
  }
}

std::span<const SweepStop> FingerSweep::sweep(std::span<const double> dofs,
                                              const Pose& X_ObjectHand) noexcept {
  const std::size_t count = std::min(dofs.size(), dofs_.size());
  std::copy_n(dofs.begin(), count, dofs_.begin());
  double longest_rad = 0.0;
  for (std::size_t d = 0; d < dofs_.size(); ++d) {
    const models::Dof& dof = hand_.dofs()[d];
    const double velocity = dof.closing_velocity_per_s;
    const double remaining = velocity > 0.0 ? dof.upper - dofs_[d] : dofs_[d] - dof.lower;
    closing_[d] = velocity != 0.0 && remaining > 0.0 ? 1 : 0;
    stops_[d] = velocity == 0.0 ? SweepStop::not_closing : SweepStop::limit;
    longest_rad = closing_[d] != 0 ? std::max(longest_rad, remaining) : longest_rad;
  }
  if (!hand_.dofs_to_joints(dofs_, joints_) ||
      !hand_.forward_kinematics_joints(joints_, X_ObjectHand, X_ObjectLink_)) {
    return stops_;
  }
  // No check at the start: the pre-grasp is legal (clear of everything), and
  // a probe merely near the surface there is not a touch.
  // Bounded: every closing DOF reaches its limit within this many steps.
  const auto steps = static_cast<std::size_t>(std::ceil(longest_rad / config_.step_rad));
  for (std::size_t step = 0; step < steps; ++step) {
    bool any = false;
    for (std::size_t d = 0; d < dofs_.size(); ++d) {
      if (closing_[d] == 0) {
        continue;
      }
      const models::Dof& dof = hand_.dofs()[d];
      const double next = dofs_[d] + std::copysign(config_.step_rad, dof.closing_velocity_per_s);
      dofs_[d] = std::clamp(next, dof.lower, dof.upper);
      any = true;
    }
    joints_.swap(previous_joints_);
    if (!any || !hand_.dofs_to_joints(dofs_, joints_) ||
        !hand_.update_kinematics_joints(joints_, previous_joints_, X_ObjectLink_, moved_links_)) {
      break;
    }
    check_contacts();
    for (std::size_t d = 0; d < dofs_.size(); ++d) {
      const models::Dof& dof = hand_.dofs()[d];
      const bool at_limit =
          dof.closing_velocity_per_s > 0.0 ? dofs_[d] >= dof.upper : dofs_[d] <= dof.lower;
      if (closing_[d] != 0 && at_limit) {
        closing_[d] = 0;  // stops_ stays `limit`
      }
    }
  }
  return stops_;
}

}  // namespace planner::search
