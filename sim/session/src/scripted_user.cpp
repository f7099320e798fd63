// The scripted user's phases and wrist motion; see the header.
#include "sim/scripted_user.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <numbers>

#include "user_alignment.hpp"

namespace sim {

namespace {

constexpr hal::TimeNs kRepressNs = 500'000'000;
constexpr double kStillBeforeCloseS = 0.5;

using detail::rotation_angle;
using detail::seconds;

}  // namespace

const char* to_string(UserPhase phase) noexcept {
  switch (phase) {
    case UserPhase::approaching:
      return "approaching";
    case UserPhase::reaching:
      return "reaching";
    case UserPhase::closing:
      return "closing";
    case UserPhase::holding:
      return "holding";
    case UserPhase::lifting:
      return "lifting";
    case UserPhase::opening:
      return "opening";
    case UserPhase::repositioning:
      return "repositioning";
    case UserPhase::done:
      return "done";
  }
  return "?";
}

ScriptedUser::ScriptedUser(const UserBehaviour& behaviour,
                           std::vector<planner::Vector3> approaches_from, const UserWorld& world,
                           ScriptedCommandInput& commands, std::uint64_t seed)
    : behaviour_(behaviour),
      approaches_from_(std::move(approaches_from)),
      world_(world),
      X_TrackerObject_(world.X_WorldTracker.inverse() * world.X_WorldObject),
      X_HandSensor_((world.X_SensorWrist * world.X_WristHand).inverse()),
      commands_(commands),
      X_ObjectHand_(planner::Pose::Identity()),
      intent_X_ObjectHand_(planner::Pose::Identity()) {
  for (planner::Vector3& direction : approaches_from_) {
    direction.normalize();
  }
  if (behaviour_.reach == ReachStyle::minimum_jerk) {
    const planner::Vector3 up_Object =
        world_.X_WorldObject.linear().transpose() * planner::Vector3::UnitZ();
    human_.emplace(behaviour_.human, up_Object, seed);
    human_start_ = draw_human_start(nullptr);
    X_ObjectHand_ = approach_pose(human_start_.from_Object, human_start_.distance_m);
  } else {
    X_ObjectHand_ = approach_start_X_ObjectHand(0);
  }
  intent_X_ObjectHand_ = X_ObjectHand_;
  target_ = X_ObjectHand_;
  last_hand_dofs_.reserve(64);
}

// As grasp-tool plan's wrist_pose: approach axis at the centre, the hand's x
// axis as close to object +z as the approach allows.
planner::Pose ScriptedUser::approach_start_X_ObjectHand(std::size_t index) const {
  return approach_pose(approaches_from_[index % approaches_from_.size()],
                       behaviour_.start_distance_m);
}

planner::Pose ScriptedUser::approach_pose(const planner::Vector3& from, double distance_m) const {
  const planner::Vector3 approach_Object = -from;
  planner::Vector3 up = planner::Vector3::UnitZ();
  if (std::abs(up.dot(approach_Object)) > 0.95) {
    up = planner::Vector3::UnitX();
  }
  planner::Matrix3 R_ObjectApproach;
  R_ObjectApproach.col(2) = approach_Object;
  R_ObjectApproach.col(0) = (up - up.dot(approach_Object) * approach_Object).normalized();
  R_ObjectApproach.col(1) = R_ObjectApproach.col(2).cross(R_ObjectApproach.col(0));
  planner::Pose X_ObjectHand = planner::Pose::Identity();
  X_ObjectHand.linear() = R_ObjectApproach * world_.R_HandApproach.transpose();
  X_ObjectHand.translation() = world_.center_Object + distance_m * from;
  return X_ObjectHand;
}

TrackerPose ScriptedUser::sensor_pose_at(hal::TimeNs /*time_ns*/) const noexcept {
  // The wrist moves a few micrometres per control cycle, so the pose of the
  // latest update stands for any time within it.
  const planner::Pose X_TrackerSensor = X_TrackerObject_ * X_ObjectHand_ * X_HandSensor_;
  TrackerPose pose;
  for (std::size_t row = 0; row < 3; ++row) {
    pose.position_m[row] = X_TrackerSensor.translation()[static_cast<Eigen::Index>(row)];
    for (std::size_t column = 0; column < 3; ++column) {
      pose.rotation[row * 3 + column] = X_TrackerSensor.linear()(static_cast<Eigen::Index>(row),
                                                                 static_cast<Eigen::Index>(column));
    }
  }
  return pose;
}

planner::Vector3 ScriptedUser::lift_offset_Object() const noexcept {
  // Straight up in the world.
  return world_.X_WorldObject.linear().transpose() *
         planner::Vector3(0.0, 0.0, behaviour_.lift ? behaviour_.lift_height_m : 0.0);
}

bool ScriptedUser::move_toward(const planner::Pose& target, double dt_s) noexcept {
  const planner::Vector3 delta = target.translation() - intent_X_ObjectHand_.translation();
  const double distance = delta.norm();
  const double step = std::min(distance, behaviour_.speed_m_per_s * dt_s);
  if (distance > 0.0) {
    intent_X_ObjectHand_.translation() += delta * (step / distance);
  }
  const double angle = rotation_angle(intent_X_ObjectHand_.linear(), target.linear());
  if (angle > 0.0) {
    const double fraction = std::min(1.0, behaviour_.turn_rad_per_s * dt_s / angle);
    const Eigen::Quaterniond from(intent_X_ObjectHand_.linear());
    const Eigen::Quaterniond to(target.linear());
    intent_X_ObjectHand_.linear() = from.slerp(fraction, to).normalized().toRotationMatrix();
  }
  return distance - step < 1e-9 &&
         rotation_angle(intent_X_ObjectHand_.linear(), target.linear()) < 1e-6;
}

void ScriptedUser::follow_intent(double dt_s) noexcept {
  const ArmLag& lag = behaviour_.arm_lag;
  if (lag.natural_frequency_hz <= 0.0) {
    X_ObjectHand_ = intent_X_ObjectHand_;
    return;
  }
  // x'' = w^2 (intent - x) - 2 zeta w x', integrated semi-implicitly (the
  // control period is far below 1/w), for the position and for the
  // rotation's error vector in the hand frame.
  const double w = 2.0 * std::numbers::pi * lag.natural_frequency_hz;
  const double damping = 2.0 * lag.damping_ratio * w;
  const planner::Vector3 position_error =
      intent_X_ObjectHand_.translation() - X_ObjectHand_.translation();
  velocity_m_per_s_ += (w * w * position_error - damping * velocity_m_per_s_) * dt_s;
  X_ObjectHand_.translation() += velocity_m_per_s_ * dt_s;
  const Eigen::AngleAxisd error(X_ObjectHand_.linear().transpose() * intent_X_ObjectHand_.linear());
  const planner::Vector3 angle_error = error.angle() * error.axis();
  angular_velocity_rad_per_s_ +=
      (w * w * angle_error - damping * angular_velocity_rad_per_s_) * dt_s;
  const planner::Vector3 turn = angular_velocity_rad_per_s_ * dt_s;
  if (turn.norm() > 0.0) {
    X_ObjectHand_.linear() = X_ObjectHand_.linear() *
                             Eigen::AngleAxisd(turn.norm(), turn.normalized()).toRotationMatrix();
  }
}

void ScriptedUser::set_phase(UserPhase phase, hal::TimeNs now_ns) noexcept {
  phase_ = phase;
  phase_since_ns_ = now_ns;
}

void ScriptedUser::start_approach(std::size_t index, hal::TimeNs now_ns) noexcept {
  approach_index_ = index % approaches_from_.size();
  const planner::Vector3& from = approaches_from_[approach_index_];
  target_ = approach_start_X_ObjectHand(approach_index_);
  target_.translation() = world_.center_Object + behaviour_.min_distance_m * from;
  set_phase(UserPhase::approaching, now_ns);
}

void ScriptedUser::next_approach(hal::TimeNs now_ns) noexcept {
  if (approaches_tried_ >= approaches_from_.size() && cycles_done_ == 0) {
    gave_up_ = true;
    set_phase(UserPhase::done, now_ns);
    return;
  }
  ++approaches_tried_;
  reposition_to_ = (approach_index_ + 1) % approaches_from_.size();
  reposition_outward_done_ = false;
  set_phase(UserPhase::repositioning, now_ns);
}

bool ScriptedUser::fingers_ready(const UserView& view,
                                 const planner::online::GraspSolution& selected,
                                 double dt_s) noexcept {
  bool preshaped = view.hand_dofs_rad.size() >= selected.dof_count;
  for (std::uint32_t dof = 0; preshaped && dof < selected.dof_count; ++dof) {
    preshaped = std::abs(view.hand_dofs_rad[dof] - selected.pregrasp_dofs_rad[dof]) <=
                behaviour_.preshape_tolerance_rad;
  }
  // Fingers that stopped short of the pre-shape (a link already touching)
  // do not keep the user waiting: once they have been still a while, close.
  bool still = view.hand_dofs_rad.size() == last_hand_dofs_.size();
  for (std::size_t dof = 0; still && dof < last_hand_dofs_.size(); ++dof) {
    still = std::abs(view.hand_dofs_rad[dof] - last_hand_dofs_[dof]) < 1e-5;
  }
  hand_still_s_ = still ? hand_still_s_ + dt_s : 0.0;
  last_hand_dofs_.assign(view.hand_dofs_rad.begin(), view.hand_dofs_rad.end());
  return preshaped || hand_still_s_ >= kStillBeforeCloseS;
}

void ScriptedUser::press_close(hal::TimeNs now_ns, UserEvents& events) noexcept {
  commands_.schedule(hal::UserCommand::close, now_ns);
  grasp_X_ObjectHand_ = X_ObjectHand_;
  last_close_press_ns_ = now_ns;
  events.close_pressed = true;
  set_phase(UserPhase::closing, now_ns);
}

void ScriptedUser::update_closing(hal::TimeNs now_ns, const UserView& view,
                                  double in_phase_s) noexcept {
  if (view.state == firmware::InteractionState::holding) {
    holding_since_ns_ = now_ns;
    set_phase(UserPhase::holding, now_ns);
  } else if (view.state != firmware::InteractionState::closing &&
             now_ns - last_close_press_ns_ >= kRepressNs) {
    // The hand did not start closing (the controller refused: tracker
    // silent): press again, as a person would.
    commands_.schedule(hal::UserCommand::close, now_ns);
    last_close_press_ns_ = now_ns;
  }
  if (phase_ == UserPhase::closing && in_phase_s > 10.0) {
    gave_up_ = true;  // the hand never held (a fault, or close refused)
    set_phase(UserPhase::done, now_ns);
  }
}

UserEvents ScriptedUser::update(hal::TimeNs now_ns, const UserView& view) noexcept {
  UserEvents events;
  if (last_update_ns_ < 0) {
    last_update_ns_ = now_ns;
    reach_started_ns_ = now_ns;
    if (human_) {
      human_->rest_at(X_ObjectHand_, seconds(now_ns));
      start_human_attempt(now_ns);
    } else {
      start_approach(0, now_ns);
    }
    return events;
  }
  const double dt_s = seconds(now_ns - last_update_ns_);
  last_update_ns_ = now_ns;
  const double in_phase_s = seconds(now_ns - phase_since_ns_);
  if (view.state != firmware::InteractionState::preshape) {
    have_last_selected_ = false;
  } else if (view.selected != nullptr) {
    last_selected_ = *view.selected;
    have_last_selected_ = true;
  }
  const bool preshaping = have_last_selected_;
  const planner::online::GraspSolution& selected = last_selected_;
  if (human_) {
    update_human(now_ns, view, dt_s, in_phase_s, events);
    follow_intent(dt_s);
    return events;
  }

  switch (phase_) {
    case UserPhase::approaching:
      if (preshaping) {
        set_phase(UserPhase::reaching, now_ns);
        break;
      }
      move_toward(target_, dt_s);
      if (in_phase_s > behaviour_.approach_timeout_s) {
        next_approach(now_ns);
      }
      break;
    case UserPhase::reaching: {
      if (!preshaping) {
        // The grasp was dropped: keep going along the approach.
        start_approach(approach_index_, now_ns);
        break;
      }
      const planner::Pose planned = planner::from_row_major(selected.X_ObjectHand);
      const auto [seen_hand, grasp] = detail::align_with_grasp(
          planned, X_ObjectHand_,
          behaviour_.follows_display ? view.believed_X_ObjectHand : nullptr);
      move_toward(grasp, dt_s);
      const double position_error = (planned.translation() - seen_hand.translation()).norm();
      const double angle_error = rotation_angle(planned.linear(), seen_hand.linear());
      const bool ready = fingers_ready(view, selected, dt_s);
      if (position_error <= behaviour_.grasp_tolerance_m &&
          angle_error <= behaviour_.grasp_tolerance_rad && ready) {
        press_close(now_ns, events);
      } else if (in_phase_s > behaviour_.reach_timeout_s) {
        next_approach(now_ns);
      }
      break;
    }
    case UserPhase::closing:
      update_closing(now_ns, view, in_phase_s);
      break;
    case UserPhase::holding:
      if (in_phase_s >= behaviour_.hold_before_lift_s) {
        target_ = X_ObjectHand_;
        target_.translation() += lift_offset_Object();
        set_phase(UserPhase::lifting, now_ns);
      }
      break;
    case UserPhase::lifting:
      if (move_toward(target_, dt_s)) {
        events.lift_done = true;
        ++cycles_done_;
        if (cycles_done_ < behaviour_.cycles) {
          commands_.schedule(hal::UserCommand::open, now_ns);
          set_phase(UserPhase::opening, now_ns);
        } else {
          set_phase(UserPhase::done, now_ns);
        }
      }
      break;
    case UserPhase::opening:
      if (in_phase_s >= behaviour_.open_wait_s) {
        ++approaches_tried_;
        reposition_to_ = (approach_index_ + 1) % approaches_from_.size();
        reposition_outward_done_ = false;
        set_phase(UserPhase::repositioning, now_ns);
      }
      break;
    case UserPhase::repositioning: {
      if (!reposition_outward_done_) {
        planner::Pose out = X_ObjectHand_;
        planner::Vector3 radial = X_ObjectHand_.translation() - world_.center_Object;
        if (radial.norm() < 1e-6) {
          radial = planner::Vector3::UnitZ();
        }
        out.translation() =
            world_.center_Object + behaviour_.start_distance_m * radial.normalized();
        if (move_toward(out, dt_s)) {
          reposition_outward_done_ = true;
        }
      } else if (move_toward(approach_start_X_ObjectHand(reposition_to_), dt_s)) {
        start_approach(reposition_to_, now_ns);
      }
      break;
    }
    case UserPhase::done:
      break;
  }
  follow_intent(dt_s);
  return events;
}

}  // namespace sim
