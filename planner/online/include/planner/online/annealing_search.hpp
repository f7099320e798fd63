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
#include "planner/search/hand_object_search.hpp"

namespace planner::online {

struct AnnealingSearchOptions {
  // Empty the stage-1 candidate buffer once its new entries are forwarded,
  // so stage 1 keeps streaming candidates instead of only ever-better ones.
  bool stream_candidates = true;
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
  std::size_t search(std::size_t max_steps, CandidateOutbox& outbox) noexcept override;

  // Hand placements evaluated so far (legality checks); any thread.
  std::uint64_t evaluations() const noexcept {
    return evaluations_.load(std::memory_order_relaxed);
  }

 private:
  const models::HandModel& hand_;
  const models::ObjectModel& object_;
  const models::SignedDistanceField& distance_field_;
  search::HandObjectSearchConfig config_;
  AnnealingSearchOptions options_;
  Pose X_ObjectHandTarget_ = Pose::Identity();
  std::unique_ptr<models::OdeThreadScope> ode_;
  std::unique_ptr<search::HandObjectSearch> search_;
  std::uint64_t last_candidate_id_ = 0;
  std::vector<double> dofs_;
  std::atomic<std::uint64_t> evaluations_{0};
};

}  // namespace planner::online
