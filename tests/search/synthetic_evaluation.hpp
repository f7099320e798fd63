// Synthetic legality checks and energies for testing the annealer without
// hand models: a quadratic bowl in the normalised search variables and
// illegal balls around chosen states.
#pragma once

#include <cmath>

#include "planner/search/approach_space.hpp"
#include "planner/search/state_evaluation.hpp"

namespace search_test {

using planner::search::ApproachSpace;
using planner::search::HandPlacement;
using planner::search::SearchState;

// E = scale * sum_i ((x_i - c_i) / range_i)^2 + offset; minimum `offset` at c.
class BowlEnergy final : public planner::search::SearchEnergy {
 public:
  BowlEnergy(const ApproachSpace& space, const SearchState& centre, double scale, double offset)
      : space_(space), centre_(centre), scale_(scale), offset_(offset) {}

  double energy(const HandPlacement& placement) noexcept override {
    ++calls_;
    double sum = 0.0;
    for (std::size_t i = 0; i < space_.variable_count(); ++i) {
      const double normalised =
          (placement.state.values[i] - centre_.values[i]) / space_.variable(i).range();
      sum += normalised * normalised;
    }
    return scale_ * sum + offset_;
  }

  long calls() const { return calls_; }

 private:
  const ApproachSpace& space_;
  SearchState centre_;
  double scale_;
  double offset_;
  long calls_ = 0;
};

// Illegal within `radius` (ApproachSpace::distance) of `centre`; radius > 1
// makes everything illegal.
class IllegalBall final : public planner::search::LegalityCheck {
 public:
  IllegalBall(const ApproachSpace& space, const SearchState& centre, double radius)
      : space_(space), centre_(centre), radius_(radius) {}

  bool is_legal(const HandPlacement& placement) noexcept override {
    ++calls_;
    return space_.distance(placement.state, centre_) >= radius_;
  }

  long calls() const { return calls_; }

 private:
  const ApproachSpace& space_;
  SearchState centre_;
  double radius_;
  long calls_ = 0;
};

class AlwaysLegal final : public planner::search::LegalityCheck {
 public:
  bool is_legal(const HandPlacement&) noexcept override { return true; }
};

}  // namespace search_test
