// Stage 1 of the planner: simulated annealing over the approach space
// (approach_space.hpp) that keeps the best unique pre-grasps in a
// CandidateBuffer for stage 2.
//
// Single-threaded and deterministic for a given seed and call sequence; the
// caller decides where it runs and bounds its time with step(n) or
// run_until(deadline). Everything is sized at construction: step(), retarget()
// and the candidate buffer never allocate (the plugged-in legality check and
// energy must not either).
//
// One iteration (the reference's SimAnn::iterate, ../shared/reference/graspit-planner.md §2):
//   1. neighbour: every searched variable moves by ingber_jump(u, T_nbr) * max_jump;
//      out-of-range values are redrawn (bounded), circular ones wrap;
//   2. up to max_neighbour_attempts neighbours are tried until one is legal;
//      if none is, the step fails and the annealing step k does not advance;
//   3. acceptance: always if better (or the current state is illegal), else
//      with probability exp(error_adjust * (E_old - E_new) / T_acc);
//   4. an accepted state with energy below candidate_energy_threshold (or below
//      the best so far) is offered to the candidate buffer.
// The reference's endless "neighbour generation" loop cannot happen: every
// loop is bounded. While the current state is illegal, after
// escape_after_failed_steps failed steps the neighbours are drawn uniformly
// over the whole space; stuck_after_failed_steps consecutive failed steps are
// reported through stuck() and counted in statistics().stuck_episodes.
#pragma once

#include <chrono>
#include <cstddef>
#include <cstdint>
#include <limits>

#include "planner/core/pose.hpp"
#include "planner/search/annealing_schedule.hpp"
#include "planner/search/approach_space.hpp"
#include "planner/search/candidate_buffer.hpp"
#include "planner/search/random.hpp"
#include "planner/search/search_state.hpp"
#include "planner/search/state_evaluation.hpp"

namespace planner::search {

struct Stage1Config {
  ApproachSpaceConfig space;
  AnnealingParameters annealing = AnnealingParameters::online();
  // k runs from annealing.initial_step for this many steps, then restarts
  // (reference on-line planner: k = 100..2000, repeated).
  std::uint64_t reanneal_after_steps = 1900;
  std::size_t max_neighbour_attempts = 11;  // reference: 11
  std::size_t max_range_redraws = 100;      // reference: forced exit after 100
  std::size_t escape_after_failed_steps = 3;
  std::size_t stuck_after_failed_steps = 100;
  CandidateBufferConfig candidates;
  // A state enters the buffer when its energy is below this (reference: 0)...
  double candidate_energy_threshold = 0.0;
  // ...or, if set, below every energy seen since the last reset or re-target
  // (the reference does this, so the user sees a pre-shape early).
  bool admit_improvements = true;
  std::uint64_t seed = 1;
};

enum class StepResult {
  accepted,  // moved to a legal neighbour
  rejected,  // a legal neighbour was found but not accepted
  failed,    // no legal neighbour within max_neighbour_attempts
};

enum class RetargetMode {
  // The search variables are kept: the searched hand moves with the user's
  // wrist (the reference's non-sticky setRefTran).
  follow_reference,
  // The object-relative hand pose is kept as far as the new cone allows: the
  // approach variables are re-expressed relative to the new reference.
  keep_hand_pose,
};

struct Stage1Statistics {
  std::uint64_t steps = 0;  // iterations, failed ones included
  std::uint64_t accepted_steps = 0;
  std::uint64_t failed_steps = 0;        // no legal neighbour found
  std::uint64_t evaluations = 0;         // legality checks (each a placed hand)
  std::uint64_t legal_evaluations = 0;   // energy evaluations
  std::uint64_t clamped_neighbours = 0;  // a variable hit the redraw bound and was clamped
  std::uint64_t escape_samples = 0;      // whole-space samples drawn while escaping
  std::uint64_t stuck_episodes = 0;      // times stuck_after_failed_steps was reached
  std::uint64_t consecutive_failed_steps = 0;
  std::uint64_t reanneals = 0;
  std::uint64_t retargets = 0;
  std::uint64_t candidates_admitted = 0;
  std::uint64_t seeds_admitted = 0;  // of which were offer_seed() states
};

class Stage1Planner {
 public:
  using Clock = std::chrono::steady_clock;

  Stage1Planner(const Stage1Config& config, LegalityCheck& legality, SearchEnergy& energy,
                const Pose& X_ObjectReference);

  // Restart from the default state at k = K0 with a new seed; the candidate
  // buffer and the statistics are cleared.
  void reset(std::uint64_t seed);

  // The user's wrist moved. Nothing is rebuilt; the current state is
  // re-evaluated on the next step. Candidates are object-relative and stay.
  void retarget(const Pose& X_ObjectReference, RetargetMode mode = RetargetMode::follow_reference);
  // Also re-ranges d from the measured object distance along the approach
  // (the reference's management pass: [min, D], default D/2); in
  // follow_reference mode d is set to the new default, as the reference does.
  void retarget(const Pose& X_ObjectReference, double object_distance_m, RetargetMode mode);

  // Jump to a given state (e.g. a seed from elsewhere); evaluated on the next step.
  void set_current_state(const SearchState& state);

  // Evaluates `state` once and, if legal, offers it to the candidate buffer
  // whatever its energy (no threshold); the annealing state is untouched.
  // For states worth a stage-2 test at once, e.g. the user's own approach
  // right after a re-target. Returns whether it was admitted.
  bool offer_seed(const SearchState& state) noexcept;

  StepResult step();
  // Runs count steps; returns how many ran (always count).
  std::size_t step(std::size_t count);
  // Steps until the deadline (checked before every step) or max_steps.
  std::size_t run_until(Clock::time_point deadline, std::size_t max_steps);

  const CandidateBuffer& candidates() const { return candidates_; }
  void clear_candidates() { candidates_.clear(); }
  const Stage1Statistics& statistics() const { return statistics_; }
  bool stuck() const {
    return statistics_.consecutive_failed_steps >= config_.stuck_after_failed_steps;
  }

  const SearchState& current_state() const { return current_; }
  bool current_legal() const { return current_legal_; }
  double current_energy() const { return current_energy_; }
  double best_energy() const { return best_energy_; }
  std::uint64_t annealing_step() const { return annealing_step_; }
  const ApproachSpace& space() const { return space_; }
  const Stage1Config& config() const { return config_; }
  const Pose& X_ObjectReference() const { return X_ObjectReference_; }
  Pose X_ObjectHand(const SearchState& state) const {
    return X_ObjectReference_ * space_.X_ReferenceHand(state);
  }

 private:
  struct Evaluation {
    bool legal = false;
    double energy = std::numeric_limits<double>::infinity();
  };

  Evaluation evaluate(const SearchState& state, Pose& X_ObjectHand_out) noexcept;
  void draw_neighbour(const SearchState& from, double temperature, SearchState& out) noexcept;
  void draw_uniform(SearchState& out) noexcept;
  void keep_inside_cone(SearchState& state) noexcept;
  void offer_candidate(const SearchState& state, const Pose& X_ObjectHand, double energy) noexcept;
  bool searched(std::size_t index) const;

  Stage1Config config_;
  LegalityCheck& legality_;
  SearchEnergy& energy_;
  ApproachSpace space_;
  CandidateBuffer candidates_;
  Xoshiro256 random_;
  Pose X_ObjectReference_;

  SearchState current_;
  bool current_legal_ = false;
  bool current_needs_evaluation_ = true;
  double current_energy_ = std::numeric_limits<double>::infinity();
  double best_energy_ = std::numeric_limits<double>::infinity();
  std::uint64_t annealing_step_ = 0;
  std::uint64_t placement_id_ = 0;
  std::uint64_t next_candidate_id_ = 1;
  Stage1Statistics statistics_;
};

}  // namespace planner::search
