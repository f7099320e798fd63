// The minimum_jerk scripted user's phases (UserBehaviour::reach): the reach,
// the corrections toward the pre-shape shown, the lift and the retry after
// a slip; the wrist intent is HumanReach's. See scripted_user.hpp.
#include <Eigen/Geometry>
#include <cmath>

#include "sim/scripted_user.hpp"
#include "user_alignment.hpp"

namespace sim {

namespace {

using detail::rotation_angle;
using detail::seconds;

// The simulated Flock's reach: a sensor at most this far from the
// transmitter (its range is 36 inches, 0.914 m), and in front of it (the
// forward hemisphere, +x of the transmitter) by at least this much.
constexpr double kTrackerReach_m = 0.85;
constexpr double kTrackerFront_m = 0.05;

}  // namespace

HumanReach::Start ScriptedUser::draw_human_start(const planner::Vector3* previous) noexcept {
  const planner::Pose X_TrackerObject = X_TrackerObject_;
  const planner::Vector3 center_Object = world_.center_Object;
  return human_->draw_start(previous, [&](const HumanReach::Start& start) {
    const planner::Vector3 p_Tracker =
        X_TrackerObject * (center_Object + start.distance_m * start.from_Object);
    return p_Tracker.norm() <= kTrackerReach_m && p_Tracker.x() >= kTrackerFront_m;
  });
}

void ScriptedUser::start_human_attempt(hal::TimeNs now_ns) noexcept {
  // Toward the object: the hand stops aim_distance_m from its centre,
  // pointing at it, unless a pre-shape shown on the way redirects it.
  human_->move_to(approach_pose(human_start_.from_Object, behaviour_.human.aim_distance_m),
                  seconds(now_ns));
  attempt_since_ns_ = now_ns;
  correction_due_ns_.reset();
  crept_in_ = false;
  set_phase(UserPhase::approaching, now_ns);
}

void ScriptedUser::human_retry(hal::TimeNs now_ns) noexcept {
  if (approaches_tried_ >= behaviour_.human.max_attempts) {
    gave_up_ = true;
    set_phase(UserPhase::done, now_ns);
    return;
  }
  ++approaches_tried_;
  ++retries_;
  const planner::Vector3 previous = human_start_.from_Object;
  human_start_ = draw_human_start(&previous);
  // Back out along where the hand is, to the new start's distance, then
  // over to the new start (so the retreat does not sweep through the object).
  planner::Pose out = intent_X_ObjectHand_;
  planner::Vector3 radial = out.translation() - world_.center_Object;
  if (radial.norm() < 1e-6) {
    radial = human_start_.from_Object;
  }
  out.translation() = world_.center_Object + human_start_.distance_m * radial.normalized();
  human_->move_to(out, seconds(now_ns));
  reposition_outward_done_ = false;
  set_phase(UserPhase::repositioning, now_ns);
}

void ScriptedUser::lift_tested(bool held, hal::TimeNs now_ns) noexcept {
  if (!awaiting_lift_verdict_) {
    return;
  }
  awaiting_lift_verdict_ = false;
  if (held) {
    return;  // done
  }
  ++slips_;
  if (approaches_tried_ >= behaviour_.human.max_attempts) {
    gave_up_ = true;
    return;
  }
  commands_.schedule(hal::UserCommand::open, now_ns);
  set_phase(UserPhase::opening, now_ns);
}

void ScriptedUser::update_human(hal::TimeNs now_ns, const UserView& view, double dt_s,
                                double in_phase_s, UserEvents& events) noexcept {
  HumanReach& reach = *human_;
  const HumanReachBehaviour& human = behaviour_.human;
  const double now_s = seconds(now_ns);
  const bool preshaping = have_last_selected_;
  switch (phase_) {
    case UserPhase::approaching:
      if (preshaping) {
        set_phase(UserPhase::reaching, now_ns);
        correction_due_ns_.reset();
        final_approach_ = false;
      } else if (seconds(now_ns - attempt_since_ns_) > behaviour_.approach_timeout_s) {
        human_retry(now_ns);  // nothing shown from here: try another side
      } else if (!crept_in_ && !reach.moving(now_s) &&
                 now_s - reach.move_end_s() >= human.reaction_s) {
        // Nothing shown at the end of the reach: creep in toward the object
        // at speed_m_per_s, to min_distance_m, as the steady user does
        // (the planner searches around where the hand is).
        const planner::Pose in = approach_pose(human_start_.from_Object, behaviour_.min_distance_m);
        const double distance_m = (in.translation() - reach.motion(now_s).X.translation()).norm();
        reach.move_to(in, now_s, /*noisy=*/true, distance_m / behaviour_.speed_m_per_s);
        crept_in_ = true;
      }
      break;
    case UserPhase::reaching: {
      if (!preshaping) {
        // The grasp was dropped: wait where the hand is for another one.
        attempt_since_ns_ = now_ns;
        set_phase(UserPhase::approaching, now_ns);
        break;
      }
      const planner::Pose planned = planner::from_row_major(last_selected_.X_ObjectHand);
      const auto [seen_hand, grasp] = detail::align_with_grasp(
          planned, X_ObjectHand_,
          behaviour_.follows_display ? view.believed_X_ObjectHand : nullptr);
      const bool at_grasp =
          (planned.translation() - seen_hand.translation()).norm() <=
              behaviour_.grasp_tolerance_m &&
          rotation_angle(planned.linear(), seen_hand.linear()) <= behaviour_.grasp_tolerance_rad;
      const bool ready = fingers_ready(view, last_selected_, dt_s);
      if ((at_grasp && ready) || in_phase_s > human.close_timeout_s) {
        // The hand stops where it is for the close: a sub-movement still in
        // flight (at the grasp on its way to its noisy end) would carry the
        // palm on, out of the grasp the fingers close for.
        reach.rest_at(reach.motion(now_s).X, now_s);
        press_close(now_ns, events);
        break;
      }
      // A correction when the hand heads elsewhere than the grasp shown (a
      // new pre-shape, or one that appeared mid-reach), or has stopped short
      // of it (the last sub-movement's miss); it starts a reaction time after
      // the user saw why.
      // Two stages, as a person brings a hand to a grasp: first to a point
      // standoff_m back along the grasp's approach axis, then straight in
      // along it (the fingers, pre-shaping as the wrist nears the grasp,
      // do not sweep through the object on a slanted path). A grasp shown
      // elsewhere than the one the hand goes for starts over at its standoff.
      const auto far_apart = [&](const planner::Pose& a, const planner::Pose& b) {
        return (a.translation() - b.translation()).norm() > human.correction_m ||
               rotation_angle(a.linear(), b.linear()) > human.correction_rad;
      };
      if (far_apart(going_for_, grasp)) {
        final_approach_ = false;
      }
      going_for_ = grasp;
      planner::Pose standoff = grasp;
      standoff.translation() -= human.standoff_m * (grasp.linear() * world_.R_HandApproach).col(2);
      if (!final_approach_ && !reach.moving(now_s) && !far_apart(reach.aim(), standoff) &&
          (X_ObjectHand_.translation() - standoff.translation()).norm() <= human.standoff_m / 2) {
        final_approach_ = true;
      }
      const planner::Pose& aim_now = final_approach_ ? grasp : standoff;
      // A correction when the hand heads elsewhere than the grasp shown (a
      // new pre-shape, one that appeared mid-reach, or the next stage), or
      // has stopped short of it (the last sub-movement's miss); it starts a
      // reaction time after the user saw why.
      const bool heading_elsewhere = far_apart(reach.aim(), aim_now);
      const bool short_of_it = !reach.moving(now_s) && !at_grasp;
      if (!heading_elsewhere && !short_of_it) {
        correction_due_ns_.reset();
      } else if (!correction_due_ns_) {
        correction_due_ns_ = now_ns + static_cast<hal::TimeNs>(human.reaction_s * 1e9);
      } else if (now_ns >= *correction_due_ns_) {
        reach.move_to(aim_now, now_s);
        correction_due_ns_.reset();
      }
      break;
    }
    case UserPhase::closing:
      update_closing(now_ns, view, in_phase_s);
      break;
    case UserPhase::holding:
      if (in_phase_s >= behaviour_.hold_before_lift_s) {
        planner::Pose up = reach.motion(now_s).X;
        up.translation() += lift_offset_Object();
        reach.move_to(up, now_s, /*noisy=*/false);
        set_phase(UserPhase::lifting, now_ns);
      }
      break;
    case UserPhase::lifting:
      if (!reach.moving(now_s)) {
        events.lift_done = true;
        ++cycles_done_;
        awaiting_lift_verdict_ = human.retry_on_slip;
        set_phase(UserPhase::done, now_ns);
      }
      break;
    case UserPhase::opening:
      if (in_phase_s >= behaviour_.open_wait_s) {
        human_retry(now_ns);
      }
      break;
    case UserPhase::repositioning:
      if (!reach.moving(now_s)) {
        if (!reposition_outward_done_) {
          reach.move_to(approach_pose(human_start_.from_Object, human_start_.distance_m), now_s);
          reposition_outward_done_ = true;
        } else {
          start_human_attempt(now_ns);
        }
      }
      break;
    case UserPhase::done:
      break;
  }
  intent_X_ObjectHand_ = reach.motion(now_s).X;
}

}  // namespace sim
