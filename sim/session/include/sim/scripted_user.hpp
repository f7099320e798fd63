// The scripted user of paper §3: moves the wrist along an approach toward the
// object; once the hand pre-shapes (the firmware selected a grasp), moves
// toward that grasp's wrist pose; presses "close" when there within
// tolerance; optionally lifts; for a soak, opens, retreats and starts again.
// No pre-shape within approach_timeout_s (or the grasp not reached within
// reach_timeout_s): tries the next approach direction of the scenario.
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
  ScriptedUser(const UserBehaviour& behaviour, std::vector<planner::Vector3> approaches_from,
               const UserWorld& world, ScriptedCommandInput& commands);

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
  UserPhase phase() const noexcept { return phase_; }
  std::uint32_t approaches_tried() const noexcept { return approaches_tried_; }
  std::uint32_t cycles_done() const noexcept { return cycles_done_; }
  bool gave_up() const noexcept { return gave_up_; }

 private:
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
};

}  // namespace sim
