// The scripted user of paper §3: moves the wrist along an approach toward the
// object; once the hand pre-shapes (the firmware selected a grasp), moves
// toward that grasp's wrist pose; presses "close" when there within
// tolerance; optionally lifts; for a soak, opens, retreats and starts again.
// No pre-shape within approach_timeout_s (or the grasp not reached within
// reach_timeout_s): tries the next approach direction of the scenario.
// With UserBehaviour::reach minimum_jerk the wrist moves as a person's
// does instead (human_reach.hpp; the phases' code for it is in
// scripted_user_human.cpp): from a random start, closing when at the grasp
// or after a timeout, and after a slip (the runner's lift test, reported by
// lift_tested) opening and reaching again from a new direction.
// It is also the tracker's WristTrajectory: the simulated Flock reads the
// sensor pose that follows from the user's wrist.
#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <vector>

#include "firmware/interaction.hpp"
#include "hal/clock.hpp"
#include "planner/core/pose.hpp"
#include "planner/online/solution_snapshot.hpp"
#include "sim/flock_tracker_simulator.hpp"
#include "sim/human_reach.hpp"
#include "sim/scenario.hpp"
#include "sim/scripted_command_input.hpp"

namespace sim {

// Where the simulated world is: fixed transforms of the run.
struct UserWorld {
  planner::Pose X_WorldObject = planner::Pose::Identity();
  planner::Pose X_WorldTracker = planner::Pose::Identity();
  planner::Pose X_SensorWrist = planner::Pose::Identity();
  planner::Pose X_WristHand = planner::Pose::Identity();
  planner::Vector3 center_Object = planner::Vector3::Zero();  // the approaches aim here
  planner::Matrix3 R_HandApproach = planner::Matrix3::Identity();
};

// What the user sees of the controller each cycle (the pre-shape and the
// planned grasp, as the paper's user sees them on screen).
struct UserView {
  firmware::InteractionState state = firmware::InteractionState::approach;
  const planner::online::GraspSolution* selected = nullptr;  // the grasp being pre-shaped
  std::span<const double> hand_dofs_rad;                     // the hand's posture now (model DOFs)
  // Where the controller believes the hand is (its filtered wrist estimate),
  // as the paper's user sees it on screen; null before the first pose.
  const planner::Pose* believed_X_ObjectHand = nullptr;
};

enum class UserPhase : std::uint8_t {
  approaching,  // along the approach direction
  reaching,     // toward the selected grasp
  closing,      // pressed "close", waiting for the hand to hold
  holding,      // waiting before the lift
  lifting,
  opening,        // pressed "open", waiting
  repositioning,  // back out and over to the next approach's start
  done,
};

const char* to_string(UserPhase phase) noexcept;

struct UserEvents {
  bool close_pressed = false;  // this update
  bool lift_done = false;      // this update: the lift finished (the runner tests the grasp)
};

class ScriptedUser final : public WristTrajectory {
 public:
  // approaches_from: unit directions from the object toward the hand (object frame).
  // seed: the minimum_jerk user's draws (start directions, noise).
  ScriptedUser(const UserBehaviour& behaviour, std::vector<planner::Vector3> approaches_from,
               const UserWorld& world, ScriptedCommandInput& commands, std::uint64_t seed = 0);

  // Start pose of approach `index` (wrist start_distance_m out, pointing at the centre).
  planner::Pose approach_start_X_ObjectHand(std::size_t index) const;

  // Once per control cycle, after the firmware's cycle. \note allocation-free
  UserEvents update(hal::TimeNs now_ns, const UserView& view) noexcept;

  // The true hand pose now (object frame).
  const planner::Pose& X_ObjectHand() const noexcept { return X_ObjectHand_; }
  // The true hand pose when "close" was last pressed.
  const planner::Pose& grasp_X_ObjectHand() const noexcept { return grasp_X_ObjectHand_; }
  TrackerPose sensor_pose_at(hal::TimeNs time_ns) const noexcept override;

  // The grasp the user is going for (the last one the controller showed), or null.
  const planner::online::GraspSolution* shown_grasp() const noexcept {
    return have_last_selected_ ? &last_selected_ : nullptr;
  }
  // The lift test's verdict on the lift just finished (minimum_jerk users
  // with retry_on_slip wait for it in phase done): a slip sends the user to
  // open and reach again, unless max_attempts are used up.
  void lift_tested(bool held, hal::TimeNs now_ns) noexcept;
  bool awaits_lift_verdict() const noexcept { return awaiting_lift_verdict_; }
  // When the first reach started (the first update), and when the hand last
  // began to hold (the controller in holding after a "close").
  hal::TimeNs reach_started_ns() const noexcept { return reach_started_ns_; }
  hal::TimeNs holding_since_ns() const noexcept { return holding_since_ns_; }
  // minimum_jerk: reaches started again (a slip, or no pre-shape in time), slips.
  std::uint32_t retries() const noexcept { return retries_; }
  std::uint32_t slips() const noexcept { return slips_; }
  UserPhase phase() const noexcept { return phase_; }
  std::uint32_t approaches_tried() const noexcept { return approaches_tried_; }
  std::uint32_t cycles_done() const noexcept { return cycles_done_; }
  bool gave_up() const noexcept { return gave_up_; }

 private:
  // The lift's move of the wrist, object frame: lift_height_m straight up in
  // the world (none with lift off).
  planner::Vector3 lift_offset_Object() const noexcept;
  // Moves toward target by at most the user's speed / turn rate over dt.
  // Returns true once there (within a hair).
  // (It moves the user's intent: the wrist follows that through the arm's
  // lag, or at once without one.)
  bool move_toward(const planner::Pose& target, double dt_s) noexcept;
  // The wrist after dt_s of following the intent (UserBehaviour::arm_lag).
  void follow_intent(double dt_s) noexcept;
  void start_approach(std::size_t index, hal::TimeNs now_ns) noexcept;
  void next_approach(hal::TimeNs now_ns) noexcept;
  void set_phase(UserPhase phase, hal::TimeNs now_ns) noexcept;
  // The hand pointing at the centre from `from`, distance_m out.
  planner::Pose approach_pose(const planner::Vector3& from, double distance_m) const;
  // The fingers show the selected pre-shape (or stopped short of it a while).
  bool fingers_ready(const UserView& view, const planner::online::GraspSolution& selected,
                     double dt_s) noexcept;
  void press_close(hal::TimeNs now_ns, UserEvents& events) noexcept;
  // The phases shared by both reach styles once "close" is pressed.
  void update_closing(hal::TimeNs now_ns, const UserView& view, double in_phase_s) noexcept;
  // minimum_jerk (scripted_user_human.cpp).
  void update_human(hal::TimeNs now_ns, const UserView& view, double dt_s, double in_phase_s,
                    UserEvents& events) noexcept;
  void start_human_attempt(hal::TimeNs now_ns) noexcept;
  void human_retry(hal::TimeNs now_ns) noexcept;
  HumanReach::Start draw_human_start(const planner::Vector3* previous) noexcept;

  UserBehaviour behaviour_;
  std::vector<planner::Vector3> approaches_from_;
  UserWorld world_;
  planner::Pose X_TrackerObject_;
  planner::Pose X_HandSensor_;
  ScriptedCommandInput& commands_;
  planner::Pose X_ObjectHand_;
  planner::Pose intent_X_ObjectHand_;  // where the user means the wrist to be
  planner::Vector3 velocity_m_per_s_ = planner::Vector3::Zero();
  planner::Vector3 angular_velocity_rad_per_s_ = planner::Vector3::Zero();  // hand frame
  planner::Pose target_ = planner::Pose::Identity();
  planner::Pose grasp_X_ObjectHand_ = planner::Pose::Identity();
  // The grasp last shown: while the controller holds the pre-shape without a
  // selection (tracker silent) the user keeps going for it.
  planner::online::GraspSolution last_selected_{};
  bool have_last_selected_ = false;
  std::vector<double> last_hand_dofs_;  // capacity reserved at construction
  double hand_still_s_ = 0.0;
  UserPhase phase_ = UserPhase::approaching;
  hal::TimeNs phase_since_ns_ = 0;
  hal::TimeNs last_update_ns_ = -1;
  hal::TimeNs last_close_press_ns_ = 0;
  std::size_t approach_index_ = 0;
  std::uint32_t approaches_tried_ = 1;
  std::uint32_t cycles_done_ = 0;
  bool gave_up_ = false;
  bool reposition_outward_done_ = false;
  std::size_t reposition_to_ = 0;
  hal::TimeNs reach_started_ns_ = 0;
  hal::TimeNs holding_since_ns_ = 0;
  // minimum_jerk
  std::optional<HumanReach> human_;
  HumanReach::Start human_start_;     // the current attempt's direction and distance
  hal::TimeNs attempt_since_ns_ = 0;  // the current attempt's reach (for approach_timeout_s)
  std::optional<hal::TimeNs> correction_due_ns_;  // a correction seen, starting after reaction_s
  planner::Pose going_for_ = planner::Pose::Identity();  // the grasp the reach goes for
  bool final_approach_ = false;
  bool crept_in_ = false;  // this attempt crept in toward the object, nothing shown yet  // past
                           // its standoff, moving in along its approach axis
  bool awaiting_lift_verdict_ = false;
  std::uint32_t retries_ = 0;
  std::uint32_t slips_ = 0;
};

}  // namespace sim
