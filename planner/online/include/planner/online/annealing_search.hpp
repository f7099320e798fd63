// Stage 1 for the on-line planner: the annealing search of planner/search
// (HandObjectSearch) behind the PreGraspSearch interface. New entries of its
// candidate buffer (by id) become candidates, with their eigengrasp
// amplitudes turned into DOF values.
#pragma once

#include <atomic>
#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

#include "planner/core/pose.hpp"
#include "planner/models/hand_model.hpp"
#include "planner/models/object_model.hpp"
#include "planner/models/ode_thread.hpp"
#include "planner/models/signed_distance_field.hpp"
#include "planner/online/stage_interfaces.hpp"
#include "planner/online/target_motion.hpp"
#include "planner/search/hand_object_search.hpp"

namespace planner::online {

struct AnnealingSearchOptions {
  // Empty the stage-1 candidate buffer once its new entries are forwarded,
  // so stage 1 keeps streaming candidates instead of only ever-better ones.
  bool stream_candidates = true;
  // A new candidate within novelty_distance (the candidate buffer's
  // distance: max of translation / 0.2 m, rotation / 2 pi, amplitude /
  // range; 0.025 = 5 mm, 9 deg or 2.5 % of an amplitude's range) of one of
  // the last recent_memory forwarded is not forwarded again. Why: the
  // annealing walk re-admits near copies of what it already sent once the
  // buffer is emptied, and stage 2, the bottleneck, closed the same failing
  // pre-grasp over and over (a level glass approach: no solution in 2 s for
  // 2 of 6 seeds). 0 turns it off.
  double novelty_distance = 0.025;
  std::size_t recent_memory = 64;
};

class AnnealingSearch final : public PreGraspSearch {
 public:
  // References must outlive this object. Nothing ODE-related is built until
  // begin_thread() runs on the planning thread.
  AnnealingSearch(const models::HandModel& hand, const models::ObjectModel& object,
                  const models::SignedDistanceField& distance_field,
                  const search::HandObjectSearchConfig& config,
                  AnnealingSearchOptions options = {});
  ~AnnealingSearch() override;

  bool begin_thread() noexcept override;
  void end_thread() noexcept override;
  void retarget(const Pose& X_ObjectHand) noexcept override;
  // A wish that differs from the one in use (another mask or weight, or an
  // amplitude moved by more than kWishChangeFraction of its scale, the
  // channel's span) is taken:
  // the energy gets it, the novelty memory is emptied (the pre-grasps sent
  // were for another posture) and the wished posture is seeded at once.
  // Smaller changes are channel noise and ignored.
  void set_posture_wish(const PostureWish& wish) noexcept override;
  static constexpr double kWishChangeFraction = 0.05;
  // Resets the annealing (hot again, from the default state) with the next
  // seed of a fixed sequence, so runs stay reproducible per seed.
  void restart() noexcept override;
  std::size_t search(std::size_t max_steps, CandidateOutbox& outbox) noexcept override;

  // Hand placements evaluated so far (legality checks); any thread.
  std::uint64_t evaluations() const noexcept {
    return evaluations_.load(std::memory_order_relaxed);
  }
  // Candidates not forwarded as near copies of recent ones; any thread.
  std::uint64_t repeats_skipped() const noexcept {
    return repeats_skipped_.load(std::memory_order_relaxed);
  }

 private:
  const models::HandModel& hand_;
  const models::ObjectModel& object_;
  const models::SignedDistanceField& distance_field_;
  search::HandObjectSearchConfig config_;
  AnnealingSearchOptions options_;
  Pose X_ObjectHandTarget_ = Pose::Identity();
  PostureWish posture_wish_{};  // in use; applied again to a search rebuilt by begin_thread()
  void apply_posture_wish() noexcept;
  std::unique_ptr<models::OdeThreadScope> ode_;
  std::unique_ptr<search::HandObjectSearch> search_;
  std::uint64_t last_candidate_id_ = 0;
  std::uint64_t restarts_ = 0;
  std::uint64_t evaluations_before_restarts_ = 0;
  // Target when recent_ was last emptied (a move beyond target_motion.hpp's
  // thresholds from it empties it again).
  Pose X_ObjectHandMemoryStart_ = Pose::Identity();
  std::vector<double> dofs_;
  std::atomic<std::uint64_t> evaluations_{0};
  std::atomic<std::uint64_t> repeats_skipped_{0};
  // Ring of the last forwarded candidates (sized in the constructor).
  bool is_repeat(const search::Candidate& found) const noexcept;
  std::vector<search::Candidate> recent_;
  std::size_t recent_count_ = 0;
  std::size_t recent_next_ = 0;
};

}  // namespace planner::online
