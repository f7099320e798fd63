// PreGraspSearch over HandObjectSearch (see annealing_search.hpp).
#include "planner/online/annealing_search.hpp"

#include <algorithm>
#include <cmath>

#include "planner/search/posed_hand.hpp"
#include "planner/search/random.hpp"

namespace planner::online {

AnnealingSearch::AnnealingSearch(const models::HandModel& hand, const models::ObjectModel& object,
                                 const models::SignedDistanceField& distance_field,
                                 const search::HandObjectSearchConfig& config,
                                 AnnealingSearchOptions options)
    : hand_(hand),
      object_(object),
      distance_field_(distance_field),
      config_(config),
      options_(options),
      dofs_(hand.dof_count()),
      recent_(options.recent_memory) {}

AnnealingSearch::~AnnealingSearch() = default;

bool AnnealingSearch::begin_thread() noexcept {
  try {
    ode_ = std::make_unique<models::OdeThreadScope>();
    search_ = std::make_unique<search::HandObjectSearch>(hand_, object_, distance_field_,
                                                         X_ObjectHandTarget_, config_);
    if (posture_wish_.any()) {
      apply_posture_wish();
      search_->retarget(X_ObjectHandTarget_);
    }
    // A new search numbers its candidates from 1 again (a stop() and start()).
    last_candidate_id_ = 0;
    return true;
  } catch (...) {
    search_.reset();
    ode_.reset();
    return false;
  }
}

void AnnealingSearch::end_thread() noexcept {
  search_.reset();
  ode_.reset();
}

bool AnnealingSearch::is_repeat(const search::Candidate& found) const noexcept {
  if (options_.novelty_distance <= 0.0) {
    return false;
  }
  const search::CandidateBuffer& buffer = search_->planner().candidates();
  for (std::size_t i = 0; i < recent_count_; ++i) {
    if (buffer.distance(recent_[i], found) < options_.novelty_distance) {
      return true;
    }
  }
  return false;
}

void AnnealingSearch::retarget(const Pose& X_ObjectHand) noexcept {
  // A new approach: old pre-grasps say nothing about it. Tracker noise (a
  // retarget every slice) is not a new approach.
  if (moved_beyond(X_ObjectHandMemoryStart_, X_ObjectHand, kNewApproachTranslation_m,
                   kNewApproachRotation_rad)) {
    recent_count_ = 0;
    X_ObjectHandMemoryStart_ = X_ObjectHand;
  }
  X_ObjectHandTarget_ = X_ObjectHand;
  if (search_) {
    search_->retarget(X_ObjectHand);
  }
}

void AnnealingSearch::set_posture_wish(const PostureWish& wish) noexcept {
  bool changed =
      wish.wished_mask != posture_wish_.wished_mask || wish.weight != posture_wish_.weight;
  const std::size_t count = std::min(hand_.eigengrasp_count(), kMaxSolutionAmplitudes);
  for (std::size_t k = 0; !changed && k < count; ++k) {
    changed = wish.wishes(k) && std::abs(wish.amplitudes[k] - posture_wish_.amplitudes[k]) >
                                    kWishChangeFraction * wish.scales[k];
  }
  if (!changed) {
    return;
  }
  posture_wish_ = wish;
  recent_count_ = 0;
  if (search_) {
    apply_posture_wish();
    search_->retarget(X_ObjectHandTarget_);
  }
}

void AnnealingSearch::apply_posture_wish() noexcept {
  const std::size_t count = std::min(hand_.eigengrasp_count(), kMaxSolutionAmplitudes);
  search_->set_posture_wish({posture_wish_.amplitudes.data(), count},
                            {posture_wish_.scales.data(), count}, posture_wish_.wished_mask,
                            posture_wish_.weight);
}

void AnnealingSearch::restart() noexcept {
  if (!search_) {
    return;
  }
  ++restarts_;
  // reset() zeroes the planner's statistics: keep the running total.
  evaluations_before_restarts_ += search_->planner().statistics().evaluations;
  // SplitMix64's finaliser of (seed, restart): streams unrelated to each
  // other and to the neighbouring runs' seeds (benchmarks use seed +
  // direction index), unlike a fixed stride, which reseed's own increment
  // would turn into overlapping states.
  search_->planner().reset(
      search::splitmix64_mix(config_.stage1.seed ^ (restarts_ * 0xD1B54A32D192ED03ull)));
  // Offers the seed pre-grasps again; the novelty memory is kept, so the
  // ones already sent are not tested twice.
  search_->retarget(X_ObjectHandTarget_);
}

std::size_t AnnealingSearch::search(std::size_t max_steps, CandidateOutbox& outbox) noexcept {
  if (!search_) {
    return 0;
  }
  search::Stage1Planner& planner = search_->planner();
  const std::size_t steps = planner.step(max_steps);
  evaluations_.store(evaluations_before_restarts_ + planner.statistics().evaluations,
                     std::memory_order_relaxed);
  std::uint64_t newest = last_candidate_id_;
  for (const search::Candidate& found : planner.candidates().candidates()) {
    if (found.id <= last_candidate_id_) {
      continue;
    }
    newest = std::max(newest, found.id);
    if (is_repeat(found)) {
      repeats_skipped_.fetch_add(1, std::memory_order_relaxed);
      continue;
    }
    // The search varies only the first eigengrasps; the rest are padded with
    // zero (the human hand has 6, two are searched).
    if (!search::amplitudes_to_dofs(hand_, found.amplitudes(), dofs_)) {
      continue;
    }
    CandidatePreGrasp candidate;
    candidate.set_X_ObjectHand(found.X_ObjectHand);
    candidate.dof_count = static_cast<std::uint32_t>(std::min(dofs_.size(), kMaxSolutionDofs));
    std::copy_n(dofs_.begin(), candidate.dof_count, candidate.dofs_rad.begin());
    candidate.energy = found.energy;
    candidate.id = found.id;
    outbox.push(candidate);
    if (!recent_.empty()) {
      recent_[recent_next_] = found;
      recent_next_ = (recent_next_ + 1) % recent_.size();
      recent_count_ = std::min(recent_count_ + 1, recent_.size());
    }
  }
  last_candidate_id_ = newest;
  if (options_.stream_candidates) {
    // Forwarded candidates live on in the outbox (energy-sorted, worst
    // dropped). Emptying the stage-1 buffer keeps it admitting: a full
    // buffer only takes states better than its worst, which starved stage 2
    // (5-15 candidates/s on level approaches).
    planner.clear_candidates();
  }
  return steps;
}

}  // namespace planner::online
