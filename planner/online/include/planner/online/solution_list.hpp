// The planner's current solutions: up to K tested grasps, re-ranked every
// slice by a score that trades grasp quality against the distance from the
// user's hand. Fixed capacity; only the stage-1 thread touches it.
//
// With the hold check (OnlinePlannerConfig::hold_check), a solution is
// shown (fill, best_shown) only once its hold check has passed; the
// planner asks for checks best-ranked first (next_unchecked) and a grasp
// that drops leaves the list (apply_hold_verdict).
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>

#include "planner/core/pose.hpp"
#include "planner/online/solution_snapshot.hpp"
#include "planner/online/tested_grasp.hpp"

namespace planner::online {

struct SolutionRanking {
  // score = quality_weight * epsilon - distance_outside_approach. With 2.0 an
  // epsilon gain of 0.1 is worth 0.2 distance units (9 degrees or 10 mm).
  double quality_weight = 2.0;
  // Solutions behind the hand (the user would have to back off) count this
  // much farther; the reference signs the distance for the same reason.
  double behind_penalty = 0.5;
  // Two solutions closer than this (translation, rotation, largest DOF
  // difference) are the same grasp: the better epsilon is kept.
  double duplicate_translation_m = 0.005;
  double duplicate_angle_rad = 0.087;  // 5 degrees
  double duplicate_dof_rad = 0.05;
  Vector3 approach_axis_Hand = Vector3::UnitZ();
};

class SolutionList {
 public:
  // capacity <= kMaxSolutions (the snapshot's size).
  SolutionList(std::size_t capacity, const SolutionRanking& ranking);

  // Offers a newly accepted grasp, scored against X_ObjectHandNow. Returns
  // true if it was kept (new, replaced a worse duplicate, or displaced the
  // worst when full). Assigns solution_id to kept grasps.
  // \note real-time safe
  bool offer(const TestedGrasp& grasp, const Pose& X_ObjectHandNow) noexcept;

  // Whether only hold-checked, held solutions are shown (default: all).
  void set_shown_only_held(bool only_held) noexcept { shown_only_held_ = only_held; }

  // The best-ranked solution whose hold check is neither done nor asked
  // for and which ranks above every checked one (it would be shown before
  // them), or kNone; mark_hold_pending(rank) records that it was asked for.
  // Why not every unchecked one: a lift test costs about 400-450 closings, and
  // a grasp ranked below the one shown is never seen unless the hand moves
  // and re-ranks it up, when it is checked then.
  static constexpr std::size_t kNone = static_cast<std::size_t>(-1);
  std::size_t next_unchecked() const noexcept;
  void mark_hold_pending(std::size_t rank) noexcept { entries_[rank].hold_pending = true; }
  // The verdict on `checked` (its solution_id): held marks the solution
  // held, dropped removes it. Returns false if the solution has left the
  // list meanwhile (displaced or replaced by a better duplicate).
  // \note real-time safe
  bool apply_hold_verdict(const TestedGrasp& checked) noexcept;

  // The best-ranked solution the user may be shown, or kNone.
  std::size_t best_shown() const noexcept;

  // Re-scores every solution against the hand's current pose, best first.
  // \note real-time safe
  void rerank(const Pose& X_ObjectHandNow) noexcept;

  // Writes the ranked solutions that may be shown into the snapshot
  // (solutions and count).
  // \note real-time safe
  void fill(SolutionSnapshot& snapshot) const noexcept;

  std::size_t size() const noexcept { return size_; }
  std::size_t capacity() const noexcept { return capacity_; }
  const TestedGrasp& operator[](std::size_t rank) const noexcept { return entries_[rank].grasp; }
  double score(std::size_t rank) const noexcept { return entries_[rank].score; }

 private:
  struct Entry {
    TestedGrasp grasp;
    double score = 0.0;
    bool hold_pending = false;  // its hold check was asked for
  };
  bool shown(const Entry& entry) const noexcept {
    return !shown_only_held_ || (entry.grasp.hold_checked && entry.grasp.held);
  }
  double score_of(const TestedGrasp& grasp, const Pose& X_ObjectHandNow) const noexcept;
  bool is_duplicate(const TestedGrasp& a, const TestedGrasp& b) const noexcept;
  void sort_by_score() noexcept;

  std::size_t capacity_;
  SolutionRanking ranking_;
  std::array<Entry, kMaxSolutions> entries_{};
  std::size_t size_ = 0;
  std::uint64_t next_solution_id_ = 1;
  bool shown_only_held_ = false;
};

}  // namespace planner::online
