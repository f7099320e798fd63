// HandModel: load-time consistency checks and the allocation-free queries.
#include "planner/models/hand_model.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace planner::models {
namespace {

[[noreturn]] void fail(const HandDescription& d, const std::string& problem) {
  throw std::runtime_error(d.source + ": hand '" + d.name + "': " + problem);
}

bool valid_index(int index, std::size_t size) {
  return index >= 0 && static_cast<std::size_t>(index) < size;
}

}  // namespace

HandModel::HandModel(HandDescription description) : d_(std::move(description)) {
  if (d_.links.empty()) {
    fail(d_, "no links");
  }
  if (d_.joints.size() > kMaxJoints) {
    fail(d_, "more than " + std::to_string(kMaxJoints) + " movable joints");
  }
  for (std::size_t i = 0; i < d_.links.size(); ++i) {
    const Link& link = d_.links[i];
    if (i > 0 && !(link.parent_link >= 0 && static_cast<std::size_t>(link.parent_link) < i)) {
      fail(d_, "link '" + link.name + "' is not listed after its parent");
    }
    if (link.joint >= 0 &&
        (!valid_index(link.joint, d_.joints.size()) ||
         d_.joints[static_cast<std::size_t>(link.joint)].child_link != static_cast<int>(i))) {
      fail(d_, "link '" + link.name + "' has an inconsistent joint index");
    }
  }
  std::vector<bool> driven(d_.joints.size(), false);
  for (const Dof& dof : d_.dofs) {
    if (!(dof.lower <= dof.upper) || !std::isfinite(dof.lower) || !std::isfinite(dof.upper)) {
      fail(d_, "DOF '" + dof.name + "' has invalid limits");
    }
    if (dof.joints.empty()) {
      fail(d_, "DOF '" + dof.name + "' drives no joint");
    }
    for (const JointCoupling& coupling : dof.joints) {
      if (!valid_index(coupling.joint, d_.joints.size())) {
        fail(d_, "DOF '" + dof.name + "' refers to an unknown joint");
      }
      if (!std::isfinite(coupling.ratio) || !std::isfinite(coupling.offset) ||
          !std::isfinite(coupling.ratio_after_breakaway)) {
        fail(d_, "DOF '" + dof.name + "' has a non-finite coupling ratio or offset");
      }
      if (driven[static_cast<std::size_t>(coupling.joint)]) {
        fail(d_, "joint '" + d_.joints[static_cast<std::size_t>(coupling.joint)].name +
                     "' is driven by two DOFs");
      }
      driven[static_cast<std::size_t>(coupling.joint)] = true;
    }
  }
  // Undriven joints must follow a mimic chain that ends at a driven joint.
  std::vector<int> state(d_.joints.size(), 0);  // 0 unvisited, 1 in progress, 2 done
  auto visit = [&](auto&& self, int joint) -> void {
    const auto j = static_cast<std::size_t>(joint);
    if (driven[j] || state[j] == 2) {
      return;
    }
    if (state[j] == 1) {
      fail(d_, "mimic cycle through joint '" + d_.joints[j].name + "'");
    }
    state[j] = 1;
    const Joint& current = d_.joints[j];
    if (!valid_index(current.mimic_of, d_.joints.size())) {
      fail(d_, "joint '" + current.name + "' is driven by no DOF and mimics no joint");
    }
    self(self, current.mimic_of);
    state[j] = 2;
    mimic_order_.push_back(joint);
  };
  for (std::size_t j = 0; j < d_.joints.size(); ++j) {
    visit(visit, static_cast<int>(j));
  }
  // Every joint a DOF closes needs a closing torque for the lift test.
  if (const auto& torque = d_.finger_drive.joint_torque_nm;
      torque && !(std::isfinite(*torque) && *torque > 0.0)) {
    fail(d_, "finger_drive.joint_torque_nm must be a positive number of N m");
  }
  for (const Dof& dof : d_.dofs) {
    if (dof.closing_velocity_per_s == 0.0 || d_.finger_drive.joint_torque_nm) {
      continue;
    }
    for (const JointCoupling& coupling : dof.joints) {
      const Joint& joint = d_.joints[static_cast<std::size_t>(coupling.joint)];
      if (!(std::isfinite(joint.effort) && joint.effort > 0.0)) {
        fail(d_, "joint '" + joint.name + "' (closed by DOF '" + dof.name +
                     "') has no positive URDF effort limit to close with; give one in the URDF "
                     "or set finger_drive.joint_torque_nm");
      }
    }
  }
  // Eigengrasps.
  const std::size_t n = d_.dofs.size();
  const auto& set = d_.eigengrasps;
  if (!set.eigengrasps.empty() || !set.origin.empty()) {
    if (set.origin.size() != n) {
      fail(d_, "eigengrasp origin has " + std::to_string(set.origin.size()) +
                   " values but the hand has " + std::to_string(n) + " DOFs");
    }
    for (std::size_t e = 0; e < set.eigengrasps.size(); ++e) {
      const Eigengrasp& eg = set.eigengrasps[e];
      if (eg.direction.size() != n) {
        fail(d_, "eigengrasp " + std::to_string(e) + " has " + std::to_string(eg.direction.size()) +
                     " values but the hand has " + std::to_string(n) + " DOFs");
      }
      double norm = 0.0;
      for (double value : eg.direction) {
        if (!std::isfinite(value)) {
          fail(d_, "eigengrasp " + std::to_string(e) + " has a non-finite value");
        }
        norm += value * value;
      }
      if (std::abs(std::sqrt(norm) - 1.0) > 1e-9) {
        fail(d_, "eigengrasp " + std::to_string(e) + " is not unit length");
      }
      if (!(eg.min_amplitude <= eg.max_amplitude)) {
        fail(d_, "eigengrasp " + std::to_string(e) + " has invalid amplitude limits");
      }
    }
    const auto k = static_cast<Eigen::Index>(set.eigengrasps.size());
    Eigen::MatrixXd basis(k, static_cast<Eigen::Index>(n));
    for (Eigen::Index e = 0; e < k; ++e) {
      for (std::size_t i = 0; i < n; ++i) {
        basis(e, static_cast<Eigen::Index>(i)) =
            set.eigengrasps[static_cast<std::size_t>(e)].direction[i];
      }
    }
    const Eigen::MatrixXd gram = basis * basis.transpose();
    Eigen::FullPivLU<Eigen::MatrixXd> lu(gram);
    if (k > 0 && lu.rank() < k) {
      fail(d_, "eigengrasps are linearly dependent");
    }
    amplitude_projection_ = k > 0 ? Eigen::MatrixXd(lu.solve(basis)) : Eigen::MatrixXd();
  }
  for (const VirtualContact& contact : d_.virtual_contacts) {
    if (!valid_index(contact.link, d_.links.size())) {
      fail(d_, "virtual contact on an unknown link");
    }
    if (!contact.position_m.allFinite() || std::abs(contact.normal.norm() - 1.0) > 1e-6) {
      fail(d_, "virtual contact on '" + d_.links[static_cast<std::size_t>(contact.link)].name +
                   "' has a non-finite position or a non-unit normal");
    }
  }
  for (const Fingertip& tip : d_.fingertips) {
    if (!valid_index(tip.link, d_.links.size())) {
      fail(d_, "fingertip on an unknown link");
    }
  }
  if (!valid_index(d_.palm_link, d_.links.size())) {
    fail(d_, "palm link unknown");
  }
  for (const auto& [a, b] : d_.self_collision_pairs) {
    if (!valid_index(a, d_.links.size()) || !valid_index(b, d_.links.size())) {
      fail(d_, "self-collision pair with an unknown link");
    }
  }
}

int HandModel::link_index(std::string_view link_name) const noexcept {
  for (std::size_t i = 0; i < d_.links.size(); ++i) {
    if (d_.links[i].name == link_name) {
      return static_cast<int>(i);
    }
  }
  return -1;
}

int HandModel::joint_index(std::string_view joint_name) const noexcept {
  for (std::size_t i = 0; i < d_.joints.size(); ++i) {
    if (d_.joints[i].name == joint_name) {
      return static_cast<int>(i);
    }
  }
  return -1;
}

int HandModel::dof_index(std::string_view dof_name) const noexcept {
  for (std::size_t i = 0; i < d_.dofs.size(); ++i) {
    if (d_.dofs[i].name == dof_name) {
      return static_cast<int>(i);
    }
  }
  return -1;
}

bool HandModel::dofs_to_joints(std::span<const double> dof_values,
                               std::span<const double> breakaway_at,
                               std::span<double> joint_values) const noexcept {
  if (dof_values.size() != d_.dofs.size() || joint_values.size() != d_.joints.size() ||
      (!breakaway_at.empty() && breakaway_at.size() != d_.dofs.size())) {
    return false;
  }
  for (std::size_t i = 0; i < d_.dofs.size(); ++i) {
    const Dof& dof = d_.dofs[i];
    const double value = dof_values[i];
    const double broke_at = breakaway_at.empty() ? std::nan("") : breakaway_at[i];
    // GraspIt's BreakAwayDOF re-engages when the DOF comes back below the
    // breakaway value; breakaway happens only while closing.
    const bool broken =
        dof.type == Dof::Type::breakaway && std::isfinite(broke_at) && value >= broke_at;
    for (const JointCoupling& coupling : dof.joints) {
      double q = coupling.ratio * value + coupling.offset;
      if (broken) {
        const double at_break = coupling.ratio * broke_at + coupling.offset;
        q = coupling.freezes_on_breakaway
                ? at_break
                : at_break + coupling.ratio_after_breakaway * (value - broke_at);
      }
      joint_values[static_cast<std::size_t>(coupling.joint)] = q;
    }
  }
  for (const int j : mimic_order_) {
    const Joint& joint = d_.joints[static_cast<std::size_t>(j)];
    joint_values[static_cast<std::size_t>(j)] =
        joint.mimic_multiplier * joint_values[static_cast<std::size_t>(joint.mimic_of)] +
        joint.mimic_offset;
  }
  return true;
}

void HandModel::clamp_dofs(std::span<double> dof_values) const noexcept {
  const std::size_t count = std::min(dof_values.size(), d_.dofs.size());
  for (std::size_t i = 0; i < count; ++i) {
    dof_values[i] = std::clamp(dof_values[i], d_.dofs[i].lower, d_.dofs[i].upper);
  }
}

bool HandModel::amplitudes_to_dofs(std::span<const double> amplitudes,
                                   std::span<double> dof_values) const noexcept {
  const auto& set = d_.eigengrasps;
  if (amplitudes.size() != set.eigengrasps.size() || dof_values.size() != d_.dofs.size() ||
      set.origin.size() != d_.dofs.size()) {
    return false;
  }
  for (std::size_t i = 0; i < dof_values.size(); ++i) {
    double value = set.origin[i];
    for (std::size_t e = 0; e < amplitudes.size(); ++e) {
      value += amplitudes[e] * set.eigengrasps[e].direction[i];
    }
    dof_values[i] = value;
  }
  clamp_dofs(dof_values);
  return true;
}

bool HandModel::dofs_to_amplitudes(std::span<const double> dof_values,
                                   std::span<double> amplitudes) const noexcept {
  const auto& set = d_.eigengrasps;
  if (amplitudes.size() != set.eigengrasps.size() || dof_values.size() != d_.dofs.size() ||
      set.origin.size() != d_.dofs.size()) {
    return false;
  }
  for (std::size_t e = 0; e < amplitudes.size(); ++e) {
    double value = 0.0;
    for (std::size_t i = 0; i < dof_values.size(); ++i) {
      value += amplitude_projection_(static_cast<Eigen::Index>(e), static_cast<Eigen::Index>(i)) *
               (dof_values[i] - set.origin[i]);
    }
    amplitudes[e] = value;
  }
  return true;
}

Pose HandModel::child_pose(std::size_t link_index, std::span<const double> joint_values,
                           std::span<const Pose> X_ObjectLink) const noexcept {
  const Link& link = d_.links[link_index];
  Pose X_ObjectChild =
      X_ObjectLink[static_cast<std::size_t>(link.parent_link)] * link.X_ParentJoint;
  if (link.joint >= 0) {
    const Joint& joint = d_.joints[static_cast<std::size_t>(link.joint)];
    const double q = joint_values[static_cast<std::size_t>(link.joint)];
    if (joint.type == Joint::Type::revolute) {
      X_ObjectChild.linear() =
          X_ObjectChild.linear() * Eigen::AngleAxisd(q, joint.axis).toRotationMatrix();
    } else {
      X_ObjectChild.translation() += X_ObjectChild.linear() * (joint.axis * q);
    }
  }
  return X_ObjectChild;
}

bool HandModel::forward_kinematics_joints(std::span<const double> joint_values,
                                          const Pose& X_ObjectHand,
                                          std::span<Pose> X_ObjectLink) const noexcept {
  if (joint_values.size() != d_.joints.size() || X_ObjectLink.size() != d_.links.size()) {
    return false;
  }
  X_ObjectLink[0] = X_ObjectHand;
  for (std::size_t i = 1; i < d_.links.size(); ++i) {
    X_ObjectLink[i] = child_pose(i, joint_values, X_ObjectLink);
  }
  return true;
}

bool HandModel::update_kinematics_joints(std::span<const double> joint_values,
                                         std::span<const double> previous_joint_values,
                                         std::span<Pose> X_ObjectLink,
                                         std::span<std::uint8_t> moved) const noexcept {
  if (joint_values.size() != d_.joints.size() || previous_joint_values.size() != d_.joints.size() ||
      X_ObjectLink.size() != d_.links.size() || moved.size() != d_.links.size()) {
    return false;
  }
  // Parents come before their children (the full pass relies on it too).
  moved[0] = 0;
  for (std::size_t i = 1; i < d_.links.size(); ++i) {
    const Link& link = d_.links[i];
    const auto joint = static_cast<std::size_t>(link.joint);
    const bool joint_moved =
        link.joint >= 0 && !(joint_values[joint] == previous_joint_values[joint]);
    moved[i] = joint_moved || moved[static_cast<std::size_t>(link.parent_link)] != 0 ? 1 : 0;
    if (moved[i] != 0) {
      X_ObjectLink[i] = child_pose(i, joint_values, X_ObjectLink);
    }
  }
  return true;
}

bool HandModel::forward_kinematics(std::span<const double> dof_values, const Pose& X_ObjectHand,
                                   std::span<Pose> X_ObjectLink) const noexcept {
  std::array<double, kMaxJoints> joint_buffer{};
  const std::span<double> joints(joint_buffer.data(), d_.joints.size());
  return dofs_to_joints(dof_values, joints) &&
         forward_kinematics_joints(joints, X_ObjectHand, X_ObjectLink);
}

bool HandModel::virtual_contact_points(std::span<const Pose> X_ObjectLink,
                                       std::span<SurfacePoint> out) const noexcept {
  if (X_ObjectLink.size() != d_.links.size() || out.size() != d_.virtual_contacts.size()) {
    return false;
  }
  for (std::size_t i = 0; i < out.size(); ++i) {
    const VirtualContact& contact = d_.virtual_contacts[i];
    const Pose& X_ObjectContactLink = X_ObjectLink[static_cast<std::size_t>(contact.link)];
    out[i].position_m = X_ObjectContactLink * contact.position_m;
    out[i].normal = X_ObjectContactLink.linear() * contact.normal;
  }
  return true;
}

bool HandModel::fingertip_points(std::span<const Pose> X_ObjectLink,
                                 std::span<Vector3> out) const noexcept {
  if (X_ObjectLink.size() != d_.links.size() || out.size() != d_.fingertips.size()) {
    return false;
  }
  for (std::size_t i = 0; i < out.size(); ++i) {
    out[i] =
        X_ObjectLink[static_cast<std::size_t>(d_.fingertips[i].link)] * d_.fingertips[i].point_m;
  }
  return true;
}

}  // namespace planner::models
