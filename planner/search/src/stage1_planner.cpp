#include "planner/search/stage1_planner.hpp"

#include <algorithm>
#include <cmath>

namespace planner::search {

namespace {

std::array<double, kMaxEigengrasps> amplitude_ranges(const ApproachSpace& space) {
  std::array<double, kMaxEigengrasps> ranges{};
  for (std::size_t i = 0; i < space.eigengrasp_count(); ++i) {
    ranges[i] = space.variable(i).range();
  }
  return ranges;
}

double wrap_into(const SearchVariable& variable, double value) {
  const double range = variable.range();
  double offset = std::fmod(value - variable.min_value, range);
  if (offset < 0.0) {
    offset += range;
  }
  return variable.min_value + offset;
}

}  // namespace

Stage1Planner::Stage1Planner(const Stage1Config& config, LegalityCheck& legality,
                             SearchEnergy& energy, const Pose& X_ObjectReference)
    : config_(config),
      legality_(legality),
      energy_(energy),
      space_(config.space),
      candidates_(config.candidates, std::span<const double>(amplitude_ranges(space_).data(),
                                                             space_.eigengrasp_count())),
      random_(config.seed),
      X_ObjectReference_(X_ObjectReference) {
  reset(config.seed);
}

void Stage1Planner::reset(std::uint64_t seed) {
  random_.reseed(seed);
  current_ = space_.default_state();
  current_legal_ = false;
  current_needs_evaluation_ = true;
  current_energy_ = std::numeric_limits<double>::infinity();
  best_energy_ = std::numeric_limits<double>::infinity();
  annealing_step_ = config_.annealing.initial_step;
  candidates_.clear();
  statistics_ = {};
}

void Stage1Planner::retarget(const Pose& X_ObjectReference, RetargetMode mode) {
  if (mode == RetargetMode::keep_hand_pose) {
    const Pose X_NewReferenceHand =
        X_ObjectReference.inverse() * X_ObjectReference_ * space_.X_ReferenceHand(current_);
    space_.express(X_NewReferenceHand, current_);
  }
  X_ObjectReference_ = X_ObjectReference;
  current_needs_evaluation_ = true;
  best_energy_ = std::numeric_limits<double>::infinity();
  ++statistics_.retargets;
}

void Stage1Planner::retarget(const Pose& X_ObjectReference, double object_distance_m,
                             RetargetMode mode) {
  const Pose X_ObjectHandBefore = X_ObjectHand(current_);
  const double default_distance_m = space_.set_object_distance(object_distance_m);
  X_ObjectReference_ = X_ObjectReference;
  if (mode == RetargetMode::keep_hand_pose) {
    space_.express(X_ObjectReference.inverse() * X_ObjectHandBefore, current_);
  } else {
    current_.values[space_.distance_index()] = default_distance_m;
  }
  current_needs_evaluation_ = true;
  best_energy_ = std::numeric_limits<double>::infinity();
  ++statistics_.retargets;
}

void Stage1Planner::set_current_state(const SearchState& state) {
  current_ = state;
  current_needs_evaluation_ = true;
}

bool Stage1Planner::offer_seed(const SearchState& state) noexcept {
  Pose X_ObjectHand_value;
  const Evaluation evaluation = evaluate(state, X_ObjectHand_value);
  if (!evaluation.legal) {
    return false;
  }
  Candidate candidate;
  candidate.id = next_candidate_id_;
  candidate.state = state;
  candidate.eigengrasp_count = space_.eigengrasp_count();
  candidate.X_ObjectHand = X_ObjectHand_value;
  candidate.energy = evaluation.energy;
  candidate.found_at_evaluation = statistics_.evaluations;
  if (!candidates_.offer(candidate)) {
    return false;
  }
  ++next_candidate_id_;
  ++statistics_.candidates_admitted;
  ++statistics_.seeds_admitted;
  return true;
}

bool Stage1Planner::searched(std::size_t index) const {
  const SearchVariable& variable = space_.variable(index);
  return variable.max_jump > 0.0 && variable.range() > 0.0;
}

Stage1Planner::Evaluation Stage1Planner::evaluate(const SearchState& state,
                                                  Pose& X_ObjectHand_out) noexcept {
  X_ObjectHand_out = X_ObjectHand(state);
  const HandPlacement placement{++placement_id_, state, space_.amplitudes(state), X_ObjectHand_out};
  ++statistics_.evaluations;
  if (!legality_.is_legal(placement)) {
    return {};
  }
  ++statistics_.legal_evaluations;
  return {true, energy_.energy(placement)};
}

void Stage1Planner::draw_neighbour(const SearchState& from, double temperature,
                                   SearchState& out) noexcept {
  out = from;
  for (std::size_t i = 0; i < space_.variable_count(); ++i) {
    if (!searched(i)) {
      continue;
    }
    const SearchVariable& variable = space_.variable(i);
    const double tolerance = 1e-7 * variable.range();
    double value = from.values[i];
    bool inside = false;
    for (std::size_t redraw = 0; redraw < config_.max_range_redraws && !inside; ++redraw) {
      value = from.values[i] + ingber_jump(random_.uniform01(), temperature) * variable.max_jump;
      if (variable.circular) {
        value = wrap_into(variable, value);
        inside = true;
      } else {
        inside = value >= variable.min_value - tolerance && value <= variable.max_value + tolerance;
      }
    }
    if (!inside) {
      ++statistics_.clamped_neighbours;
    }
    out.values[i] = std::clamp(value, variable.min_value, variable.max_value);
  }
  keep_inside_cone(out);
}

void Stage1Planner::draw_uniform(SearchState& out) noexcept {
  out = current_;
  for (std::size_t i = 0; i < space_.variable_count(); ++i) {
    if (searched(i)) {
      const SearchVariable& variable = space_.variable(i);
      out.values[i] = variable.min_value + random_.uniform01() * variable.range();
    }
  }
  keep_inside_cone(out);
  ++statistics_.escape_samples;
}

void Stage1Planner::keep_inside_cone(SearchState& state) noexcept {
  // Rejection keeps the distribution; the shrink only bounds the loop.
  const std::size_t w1 = space_.wrist1_index();
  const std::size_t w2 = space_.wrist2_index();
  for (std::size_t redraw = 0; redraw < config_.max_range_redraws &&
                               !space_.angles_inside_cone(state.values[w1], state.values[w2]);
       ++redraw) {
    for (const std::size_t i : {w1, w2}) {
      const SearchVariable& variable = space_.variable(i);
      state.values[i] = variable.min_value + random_.uniform01() * variable.range();
    }
  }
  if (space_.shrink_into_cone(state)) {
    ++statistics_.clamped_neighbours;
  }
}

void Stage1Planner::offer_candidate(const SearchState& state, const Pose& X_ObjectHand_value,
                                    double energy) noexcept {
  const bool below_threshold = energy < config_.candidate_energy_threshold;
  const bool improvement = config_.admit_improvements && energy < best_energy_;
  best_energy_ = std::min(best_energy_, energy);
  if (!below_threshold && !improvement) {
    return;
  }
  if (energy >= candidates_.admission_energy()) {
    return;  // cheap early out: cannot enter a full buffer
  }
  Candidate candidate;
  candidate.id = next_candidate_id_;
  candidate.state = state;
  candidate.eigengrasp_count = space_.eigengrasp_count();
  candidate.X_ObjectHand = X_ObjectHand_value;
  candidate.energy = energy;
  candidate.found_at_evaluation = statistics_.evaluations;
  if (candidates_.offer(candidate)) {
    ++next_candidate_id_;
    ++statistics_.candidates_admitted;
  }
}

StepResult Stage1Planner::step() {
  ++statistics_.steps;
  Pose X_ObjectHand_value;
  if (current_needs_evaluation_) {
    const Evaluation evaluation = evaluate(current_, X_ObjectHand_value);
    current_legal_ = evaluation.legal;
    current_energy_ = evaluation.energy;
    current_needs_evaluation_ = false;
  }

  // While the current state is illegal its neighbourhood may be all illegal
  // too (a start inside the object): after a few failed steps, sample the
  // whole space instead.
  const bool escaping =
      !current_legal_ && statistics_.consecutive_failed_steps >= config_.escape_after_failed_steps;
  const double neighbour_T = neighbour_temperature(config_.annealing, annealing_step_);
  SearchState neighbour;
  Evaluation evaluation;
  for (std::size_t attempt = 0; attempt < config_.max_neighbour_attempts && !evaluation.legal;
       ++attempt) {
    if (escaping) {
      draw_uniform(neighbour);
    } else {
      draw_neighbour(current_, neighbour_T, neighbour);
    }
    evaluation = evaluate(neighbour, X_ObjectHand_value);
  }
  if (!evaluation.legal) {
    ++statistics_.failed_steps;
    if (++statistics_.consecutive_failed_steps == config_.stuck_after_failed_steps) {
      ++statistics_.stuck_episodes;
    }
    return StepResult::failed;
  }
  statistics_.consecutive_failed_steps = 0;

  bool accept = !current_legal_ || evaluation.energy < current_energy_;
  if (!accept) {
    const double acceptance_T = acceptance_temperature(config_.annealing, annealing_step_);
    const double probability = std::exp(config_.annealing.error_adjust *
                                        (current_energy_ - evaluation.energy) / acceptance_T);
    accept = probability > random_.uniform01();
  }

  if (++annealing_step_ >= config_.annealing.initial_step + config_.reanneal_after_steps) {
    annealing_step_ = config_.annealing.initial_step;
    ++statistics_.reanneals;
  }

  if (!accept) {
    return StepResult::rejected;
  }
  current_ = neighbour;
  current_legal_ = true;
  current_energy_ = evaluation.energy;
  ++statistics_.accepted_steps;
  offer_candidate(current_, X_ObjectHand_value, current_energy_);
  return StepResult::accepted;
}

std::size_t Stage1Planner::step(std::size_t count) {
  for (std::size_t i = 0; i < count; ++i) {
    step();
  }
  return count;
}

std::size_t Stage1Planner::run_until(Clock::time_point deadline, std::size_t max_steps) {
  std::size_t done = 0;
  while (done < max_steps && Clock::now() < deadline) {
    step();
    ++done;
  }
  return done;
}

}  // namespace planner::search
