// Approach-to-contact and finger closing with conservative advancement and
// bisection (see hand_closer.hpp).
#include "planner/closing/hand_closer.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace planner::closing {

namespace {
constexpr double kInfinity = std::numeric_limits<double>::infinity();
constexpr std::size_t kContactScratch = 64;

models::LinkMask bit(std::size_t link) {
  return models::LinkMask{1} << link;
}
}  // namespace

HandCloser::HandCloser(const models::HandModel& hand, const ClearanceField& clearance,
                       const LinkSurfaceSamples& samples, models::CollisionWorld& world,
                       const ClosingConfig& config, const MonotonicClock* clock)
    : hand_(hand),
      clearance_(clearance),
      samples_(samples),
      world_(world),
      config_(config),
      clock_(clock) {
  if (hand.dof_count() > kMaxClosingDofs || hand.link_count() > 64) {
    throw std::invalid_argument("HandCloser: hand '" + hand.name() +
                                "' has more DOFs or links than the planner supports");
  }
  if (samples.link_count() != hand.link_count()) {
    throw std::invalid_argument("HandCloser: surface samples are for another hand");
  }
  const std::size_t links = hand.link_count();
  link_chain_joints_.resize(links);
  link_has_samples_.resize(links);
  for (std::size_t link = 0; link < links; ++link) {
    for (int current = static_cast<int>(link); current >= 0;
         current = hand.links()[static_cast<std::size_t>(current)].parent_link) {
      const int joint = hand.links()[static_cast<std::size_t>(current)].joint;
      if (joint >= 0) {
        link_chain_joints_[link].push_back(joint);
      }
    }
    link_has_samples_[link] = samples.link(link).points_Link.empty() ? 0 : 1;
  }
  // Undriven joints that mimic others, sources first (bounded passes).
  std::vector<std::uint8_t> resolved(hand.joint_count(), 0);
  for (const models::Dof& dof : hand.dofs()) {
    for (const models::JointCoupling& coupling : dof.joints) {
      resolved[static_cast<std::size_t>(coupling.joint)] = 1;
    }
  }
  for (std::size_t pass = 0; pass < hand.joint_count(); ++pass) {
    for (std::size_t j = 0; j < hand.joint_count(); ++j) {
      const int source = hand.joints()[j].mimic_of;
      if (resolved[j] == 0 && source >= 0 && resolved[static_cast<std::size_t>(source)] != 0) {
        mimic_order_.push_back(static_cast<int>(j));
        resolved[j] = 1;
      }
    }
  }
  // The palm side: links no closing DOF moves (the palm, and the Barrett
  // knuckles, which stand proud of the palm face and only move with the
  // spread). Touching any of them counts as the palm touching.
  link_is_palm_side_.assign(links, 1);
  for (const models::Dof& dof : hand.dofs()) {
    if (dof.closing_velocity_per_s == 0.0) {
      continue;
    }
    for (std::size_t link = 0; link < links; ++link) {
      for (const int j : link_chain_joints_[link]) {
        for (const models::JointCoupling& coupling : dof.joints) {
          const int source = hand.joints()[static_cast<std::size_t>(j)].mimic_of;
          if (coupling.joint == j || (source >= 0 && coupling.joint == source)) {
            link_is_palm_side_[link] = 0;
          }
        }
      }
    }
  }
  joints_.resize(hand.joint_count());
  trial_dofs_.resize(hand.dof_count());
  base_dofs_.resize(hand.dof_count());
  breakaway_.resize(hand.dof_count());
  active_.resize(hand.dof_count());
  joint_rates_.resize(hand.joint_count());
  joint_per_dof_.resize(hand.dof_count() * hand.joint_count());
  X_ObjectLink_.resize(links);
  X_ObjectLinkTrial_.resize(links);
  contact_scratch_.resize(kContactScratch);
  link_touching_.resize(links);
  result_.dof_count = static_cast<std::uint32_t>(hand.dof_count());
}

bool HandCloser::out_of_budget() noexcept {
  if (result_.steps >= config_.max_steps) {
    result_.status = ClosingStatus::step_cap_reached;
    return true;
  }
  if (clock_ != nullptr && clock_->now_ns() > deadline_ns_) {
    result_.status = ClosingStatus::time_budget_reached;
    return true;
  }
  return false;
}

bool HandCloser::place(std::span<const double> dofs, std::span<Pose> X_ObjectLink) noexcept {
  ++result_.steps;
  return hand_.dofs_to_joints(dofs, breakaway_, joints_) &&
         hand_.forward_kinematics_joints(joints_, X_ObjectHand_, X_ObjectLink);
}

bool HandCloser::any_link_inside(std::span<const Pose> X_ObjectLink) const noexcept {
  // ODE's trimesh colliders test triangles against the link shapes, so a
  // link wholly inside the object meets none and is not reported; one
  // surface sample per link inside the object (exact distance) catches it
  // (a link crossing the surface is ODE's to find). From a valid start the
  // conservative advancement never lets a link pass wholly through.
  for (std::size_t link = 0; link < hand_.link_count(); ++link) {
    if (link_has_samples_[link] != 0 &&
        clearance_.exact_distance(X_ObjectLink[link] * samples_.link(link).points_Link.front()) <
            -config_.contact_tolerance_m) {
      return true;
    }
  }
  return false;
}

double HandCloser::clearance_m(std::size_t link, const Pose& X_ObjectLink,
                               double enough_m) const noexcept {
  // Any clearance past the cap gives the same, capped, step.
  const double cap_m = config_.max_step_motion_m / config_.advancement_fraction;
  return link_clearance_lower_bound_m(
      samples_.link(link), X_ObjectLink,
      [this](const Vector3& p_Object) { return clearance_.distance(p_Object); },
      std::min(cap_m, enough_m));
}

void HandCloser::update_joint_rates() noexcept {
  const std::size_t joint_count = hand_.joint_count();
  std::fill(joint_per_dof_.begin(), joint_per_dof_.end(), 0.0);
  std::fill(joint_rates_.begin(), joint_rates_.end(), 0.0);
  for (std::size_t d = 0; d < hand_.dof_count(); ++d) {
    const models::Dof& dof = hand_.dofs()[d];
    const bool broken = dof.type == models::Dof::Type::breakaway && std::isfinite(breakaway_[d]);
    double* row = &joint_per_dof_[d * joint_count];
    for (const models::JointCoupling& coupling : dof.joints) {
      row[coupling.joint] = !broken                         ? coupling.ratio
                            : coupling.freezes_on_breakaway ? 0.0
                                                            : coupling.ratio_after_breakaway;
    }
    for (const int j : mimic_order_) {
      const models::Joint& joint = hand_.joints()[static_cast<std::size_t>(j)];
      row[j] = joint.mimic_multiplier * row[joint.mimic_of];
    }
    if (active_[d] != 0) {
      for (std::size_t j = 0; j < joint_count; ++j) {
        joint_rates_[j] += dof.closing_velocity_per_s * row[j];
      }
    }
  }
}

models::LinkMask HandCloser::moving_links() const noexcept {
  models::LinkMask mask = 0;
  for (std::size_t link = 0; link < hand_.link_count(); ++link) {
    if (link_has_samples_[link] == 0) {
      continue;
    }
    for (const int j : link_chain_joints_[link]) {
      if (joint_rates_[static_cast<std::size_t>(j)] != 0.0) {
        mask |= bit(link);
        break;
      }
    }
  }
  return mask;
}

double HandCloser::link_speed_bound(std::size_t link,
                                    std::span<const Pose> X_ObjectLink) const noexcept {
  // |v_p| <= sum over the joints above the link of |rate| x (distance from the
  // joint origin to the link's bounding sphere, plus its radius).
  const LinkSamples& samples = samples_.link(link);
  const Vector3 center_Object = X_ObjectLink[link] * samples.center_Link;
  double speed = 0.0;
  for (const int j : link_chain_joints_[link]) {
    const double rate = std::abs(joint_rates_[static_cast<std::size_t>(j)]);
    if (rate == 0.0) {
      continue;
    }
    const models::Joint& joint = hand_.joints()[static_cast<std::size_t>(j)];
    if (joint.type == models::Joint::Type::prismatic) {
      speed += rate;
    } else {
      const Vector3& origin_Object =
          X_ObjectLink[static_cast<std::size_t>(joint.child_link)].translation();
      speed += rate * ((center_Object - origin_Object).norm() + samples.radius_m);
    }
  }
  return speed;
}

std::size_t HandCloser::touching_links(std::span<const Pose> X_ObjectLink,
                                       models::LinkMask mask) noexcept {
  std::fill(link_touching_.begin(), link_touching_.end(), 0);
  const std::size_t count = world_.contacts(X_ObjectLink, mask, contact_scratch_);
  std::size_t touching = 0;
  auto mark = [&](int link) {
    if (link >= 0 && (mask & bit(static_cast<std::size_t>(link))) != 0 &&
        link_touching_[static_cast<std::size_t>(link)] == 0) {
      link_touching_[static_cast<std::size_t>(link)] = 1;
      ++touching;
    }
  };
  for (std::size_t i = 0; i < count; ++i) {
    mark(contact_scratch_[i].link);
    if (contact_scratch_[i].other == models::CollisionContact::Other::link) {
      mark(contact_scratch_[i].other_index);
    }
  }
  return touching;
}

void HandCloser::stop_dofs_driving(std::size_t link, std::span<const double> dofs) noexcept {
  const std::size_t joint_count = hand_.joint_count();
  for (std::size_t d = 0; d < hand_.dof_count(); ++d) {
    if (active_[d] == 0) {
      continue;
    }
    const double* row = &joint_per_dof_[d * joint_count];
    // The joint nearest the touching link that this DOF moves.
    int nearest_joint = -1;
    for (const int j : link_chain_joints_[link]) {
      if (row[j] != 0.0) {
        nearest_joint = j;
        break;
      }
    }
    if (nearest_joint < 0) {
      continue;
    }
    const models::Dof& dof = hand_.dofs()[d];
    bool freezes = false;
    for (const models::JointCoupling& coupling : dof.joints) {
      if (coupling.joint == nearest_joint) {
        freezes = coupling.freezes_on_breakaway;
      }
    }
    if (dof.type == models::Dof::Type::breakaway && freezes && !std::isfinite(breakaway_[d])) {
      breakaway_[d] = dofs[d];  // the proximal link stops; the distal keeps closing
    } else {
      active_[d] = 0;
      result_.stop[d] = DofStop::contact;
    }
  }
}

void HandCloser::approach(std::span<double> dofs) noexcept {
  const Vector3 approach_Object = X_ObjectHand_.linear() * hand_.X_HandApproach().linear().col(2);
  models::LinkMask all_links = 0;
  for (std::size_t link = 0; link < hand_.link_count(); ++link) {
    if (link_has_samples_[link] != 0) {
      all_links |= bit(link);
    }
  }
  const Pose X_ObjectHandStart = X_ObjectHand_;
  double moved_m = 0.0;
  bool touched = false;
  while (moved_m < config_.approach_max_m && !out_of_budget()) {
    // The nearest link sets the step: each link is only measured as far as
    // it could beat the nearest so far (exact below that, see
    // link_clearance_lower_bound_m).
    double clearance = kInfinity;
    for (std::size_t link = 0; link < hand_.link_count(); ++link) {
      if (link_has_samples_[link] != 0) {
        clearance = std::min(clearance, clearance_m(link, X_ObjectLink_[link], clearance));
      }
    }
    double step_m = std::clamp(clearance * config_.advancement_fraction, config_.min_step_motion_m,
                               config_.max_step_motion_m);
    step_m = std::min(step_m, config_.approach_max_m - moved_m);
    auto shift = [&](double distance_m) {
      ++result_.steps;
      for (std::size_t link = 0; link < hand_.link_count(); ++link) {
        X_ObjectLinkTrial_[link] = X_ObjectLink_[link];
        X_ObjectLinkTrial_[link].translation() += distance_m * approach_Object;
      }
    };
    shift(step_m);
    if (!world_.hand_collides(X_ObjectLinkTrial_, all_links)) {
      moved_m += step_m;
      std::swap(X_ObjectLink_, X_ObjectLinkTrial_);
      continue;
    }
    double free_m = 0.0;
    double hit_m = step_m;
    while (hit_m - free_m > config_.contact_tolerance_m && !out_of_budget()) {
      const double mid_m = 0.5 * (free_m + hit_m);
      shift(mid_m);
      (world_.hand_collides(X_ObjectLinkTrial_, all_links) ? hit_m : free_m) = mid_m;
    }
    shift(hit_m);
    moved_m += hit_m;
    std::swap(X_ObjectLink_, X_ObjectLinkTrial_);
    touching_links(X_ObjectLink_, all_links);
    for (std::size_t link = 0; link < hand_.link_count(); ++link) {
      touched = touched || (link_touching_[link] != 0 && link_is_palm_side_[link] != 0);
    }
    break;
  }
  if (touched) {
    X_ObjectHand_.translation() += moved_m * approach_Object;
    result_.approach_moved_m = moved_m;
    result_.palm_touched = true;
  } else {
    // The palm did not touch: undo, which still allows fingertip grasps.
    X_ObjectHand_ = X_ObjectHandStart;
    place(dofs, X_ObjectLink_);
  }
}

HandCloser::FingerStep HandCloser::plan_finger_step(std::span<const double> dofs,
                                                    models::LinkMask mask) noexcept {
  // One time step for every DOF (the reference's autoGrasp): the longest
  // that moves each link at most its fraction of clearance. (Per-DOF steps,
  // each finger held only by its own links, were measured on the
  // closing_verdicts set: 47 instead of 49 steps per closing, but fingers
  // meeting each other ended up to 0.19 rad elsewhere; not worth it.)
  double step_s = kInfinity;
  double max_speed = 0.0;
  for (std::size_t link = 0; link < hand_.link_count(); ++link) {
    if ((mask & bit(link)) == 0) {
      continue;
    }
    const double speed = link_speed_bound(link, X_ObjectLink_);
    max_speed = std::max(max_speed, speed);
    if (speed > 0.0) {
      // Measured only as far as it could shorten the step found so far.
      const double could_limit_m = step_s * speed / config_.advancement_fraction;
      const double clearance = std::max(clearance_m(link, X_ObjectLink_[link], could_limit_m), 0.0);
      step_s = std::min(step_s, clearance * config_.advancement_fraction / speed);
    }
  }
  if (max_speed > 0.0) {
    step_s = std::clamp(step_s, config_.min_step_motion_m / max_speed,
                        config_.max_step_motion_m / max_speed);
  }
  // Never step past a limit: a DOF that reaches it stops there exactly.
  for (std::size_t d = 0; d < hand_.dof_count(); ++d) {
    if (active_[d] == 0) {
      continue;
    }
    const models::Dof& dof = hand_.dofs()[d];
    const double velocity = dof.closing_velocity_per_s;
    const double to_limit_s =
        velocity > 0.0 ? (dof.upper - dofs[d]) / velocity : (dof.lower - dofs[d]) / velocity;
    step_s = std::min(step_s, to_limit_s);
  }
  return {step_s, step_s * max_speed};
}

void HandCloser::advance_fingers(double dt_s) noexcept {
  for (std::size_t d = 0; d < hand_.dof_count(); ++d) {
    trial_dofs_[d] = base_dofs_[d];
    if (active_[d] != 0) {
      const models::Dof& dof = hand_.dofs()[d];
      trial_dofs_[d] =
          std::clamp(base_dofs_[d] + dof.closing_velocity_per_s * dt_s, dof.lower, dof.upper);
    }
  }
  place(trial_dofs_, X_ObjectLinkTrial_);
}

void HandCloser::close_fingers(std::span<double> dofs) noexcept {
  const std::size_t dof_count = hand_.dof_count();
  for (std::size_t d = 0; d < dof_count; ++d) {
    const models::Dof& dof = hand_.dofs()[d];
    const double velocity = dof.closing_velocity_per_s;
    const bool at_limit =
        (velocity > 0.0 && dofs[d] >= dof.upper) || (velocity < 0.0 && dofs[d] <= dof.lower);
    active_[d] = velocity != 0.0 && !at_limit ? 1 : 0;
    result_.stop[d] = velocity == 0.0 ? DofStop::not_moving
                      : at_limit      ? DofStop::limit
                                      : DofStop::unfinished;
  }
  while (true) {
    bool any_active = false;
    for (std::size_t d = 0; d < dof_count; ++d) {
      any_active = any_active || active_[d] != 0;
    }
    if (!any_active) {
      result_.status = ClosingStatus::converged;
      return;
    }
    if (out_of_budget()) {
      return;
    }
    update_joint_rates();
    const models::LinkMask mask = moving_links();
    const FingerStep step = plan_finger_step(dofs, mask);
    std::copy(dofs.begin(), dofs.end(), base_dofs_.begin());
    advance_fingers(step.step_s);
    if (mask == 0 || !world_.hand_collides(X_ObjectLinkTrial_, mask)) {
      std::copy(trial_dofs_.begin(), trial_dofs_.end(), dofs.begin());
      std::swap(X_ObjectLink_, X_ObjectLinkTrial_);
    } else {
      // Bisect to the first touch along the step, then keep the touching side.
      double free_fraction = 0.0;
      double hit_fraction = 1.0;
      while ((hit_fraction - free_fraction) * step.max_motion_m > config_.contact_tolerance_m &&
             !out_of_budget()) {
        const double mid_fraction = 0.5 * (free_fraction + hit_fraction);
        advance_fingers(step.step_s * mid_fraction);
        (world_.hand_collides(X_ObjectLinkTrial_, mask) ? hit_fraction : free_fraction) =
            mid_fraction;
      }
      advance_fingers(step.step_s * hit_fraction);
      std::copy(trial_dofs_.begin(), trial_dofs_.end(), dofs.begin());
      std::swap(X_ObjectLink_, X_ObjectLinkTrial_);
      if (touching_links(X_ObjectLink_, mask) > 0) {
        for (std::size_t link = 0; link < hand_.link_count(); ++link) {
          if (link_touching_[link] != 0) {
            stop_dofs_driving(link, dofs);
          }
        }
      }
    }
    for (std::size_t d = 0; d < dof_count; ++d) {
      const models::Dof& dof = hand_.dofs()[d];
      if (active_[d] != 0 && (dofs[d] >= dof.upper || dofs[d] <= dof.lower) &&
          ((dof.closing_velocity_per_s > 0.0) == (dofs[d] >= dof.upper))) {
        active_[d] = 0;
        result_.stop[d] = DofStop::limit;
      }
    }
  }
}

const ClosingResult& HandCloser::close(const Pose& X_ObjectHand,
                                       std::span<const double> pregrasp_dofs) noexcept {
  result_.status = ClosingStatus::converged;
  result_.steps = 0;
  result_.approach_steps = 0;
  result_.approach_moved_m = 0.0;
  result_.palm_touched = false;
  result_.breakaway_at.fill(std::nan(""));
  result_.stop.fill(DofStop::not_moving);
  deadline_ns_ = clock_ != nullptr ? clock_->now_ns() + config_.time_budget_ns : 0;
  X_ObjectHand_ = X_ObjectHand;
  const std::size_t dof_count = hand_.dof_count();
  std::span<double> dofs(result_.dofs.data(), dof_count);
  for (std::size_t d = 0; d < dof_count; ++d) {
    dofs[d] = d < pregrasp_dofs.size() ? pregrasp_dofs[d] : hand_.dofs()[d].lower;
    breakaway_[d] = std::nan("");
  }
  hand_.clamp_dofs(dofs);
  if (!place(dofs, X_ObjectLink_) || world_.hand_collides(X_ObjectLink_) ||
      any_link_inside(X_ObjectLink_)) {
    result_.status = ClosingStatus::invalid_start;
    result_.X_ObjectHand = X_ObjectHand_;
    return result_;
  }
  if (config_.approach_to_contact) {
    approach(dofs);
    result_.approach_steps = result_.steps;
  }
  close_fingers(dofs);
  for (std::size_t d = 0; d < dof_count; ++d) {
    result_.breakaway_at[d] = breakaway_[d];
  }
  result_.X_ObjectHand = X_ObjectHand_;
  return result_;
}

}  // namespace planner::closing
