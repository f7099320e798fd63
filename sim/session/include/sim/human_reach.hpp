// The motor side of the minimum_jerk scripted user (UserBehaviour::reach):
// where each attempt starts (a random direction above the table, a random
// distance), and the wrist intent as a chain of minimum-jerk sub-movements
// whose ends miss their aims by signal-dependent noise and whose paths wander
// a little. What to aim at (the object, the pre-shape shown, the lift) is
// the scripted user's decision (scripted_user_human.cpp). Deterministic for
// a seed; no allocation after construction.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <random>

#include "sim/minimum_jerk.hpp"
#include "sim/scenario.hpp"

namespace sim {

class HumanReach {
 public:
  // world_up_Object: the world's up direction in the object frame (the table's normal).
  HumanReach(const HumanReachBehaviour& behaviour, const planner::Vector3& world_up_Object,
             std::uint64_t seed);

  // A start for the next attempt: a unit direction from the object toward the
  // hand (object frame) at least behaviour.min_elevation_rad above the table
  // and, for a retry, at least 0.5 rad from `previous`; accepted(position)
  // (the start position for that direction at distance_m) may refuse it
  // (the tracker's range), up to 64 draws.
  struct Start {
    planner::Vector3 from_Object = planner::Vector3::UnitZ();
    double distance_m = 0.3;
  };
  template <typename Accepted>
  Start draw_start(const planner::Vector3* previous, Accepted accepted) noexcept;

  // The wrist intent begins here, at rest.
  void rest_at(const planner::Pose& X_ObjectHand, double now_s) noexcept;
  // A sub-movement from where the intent is now toward aim: duration by
  // Fitts' law, its end missing aim by the endpoint noise, its path bent by
  // the path noise (noisy = false: exact, as for the lift); it takes at
  // least min_duration_s (a slow, deliberate move).
  void move_to(const planner::Pose& aim, double now_s, bool noisy = true,
               double min_duration_s = 0.0) noexcept;

  PoseMotion motion(double now_s) const noexcept { return move_.at(now_s - move_start_s_); }
  bool moving(double now_s) const noexcept { return now_s - move_start_s_ < move_.duration_s(); }
  // The pose the current sub-movement was aimed at (before its noise).
  const planner::Pose& aim() const noexcept { return aim_; }
  double move_end_s() const noexcept { return move_start_s_ + move_.duration_s(); }
  std::uint32_t moves() const noexcept { return moves_; }

  // Fitts' law duration for a move of this distance and angle.
  double duration_s(double distance_m, double angle_rad) const noexcept;

 private:
  double uniform(double low, double high) noexcept;
  double normal() noexcept { return normal_(random_); }
  planner::Vector3 draw_direction() noexcept;

  HumanReachBehaviour behaviour_;
  planner::Vector3 up_Object_;
  std::mt19937_64 random_;
  std::normal_distribution<double> normal_{0.0, 1.0};
  MinimumJerkPoseMove move_;
  double move_start_s_ = 0.0;
  planner::Pose aim_ = planner::Pose::Identity();
  std::uint32_t moves_ = 0;
};

template <typename Accepted>
HumanReach::Start HumanReach::draw_start(const planner::Vector3* previous,
                                         Accepted accepted) noexcept {
  Start start;
  for (int draw = 0; draw < 64; ++draw) {
    start.from_Object = draw_direction();
    start.distance_m = uniform(behaviour_.start_distance_min_m, behaviour_.start_distance_max_m);
    const bool new_direction =
        previous == nullptr ||
        std::acos(std::clamp(start.from_Object.dot(*previous), -1.0, 1.0)) >= 0.5;
    if (new_direction && accepted(start)) {
      break;
    }
  }
  return start;
}

}  // namespace sim
