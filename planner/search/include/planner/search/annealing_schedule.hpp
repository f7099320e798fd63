// Ingber-style ("very fast simulated re-annealing") schedule: neighbour
// generation and acceptance cool on separate schedules,
//   T_nbr(k) = NBR_ADJ * T0 * exp(-YC * k^(1/YDIMS)),
//   T_acc(k) = T0 * exp(-HC * k^(1/HDIMS)),
// and a worse state is accepted with probability exp(ERR_ADJ * (E_old - E_new) / T_acc).
// The presets are the reference planner's constant sets
// (../shared/reference/graspit-planner.md §2); ONLINE is the default.
#pragma once

#include <cstdint>

namespace planner::search {

struct AnnealingParameters {
  double neighbour_cooling;      // YC
  double acceptance_cooling;     // HC
  double neighbour_dimensions;   // YDIMS
  double acceptance_dimensions;  // HDIMS
  double neighbour_adjust;       // NBR_ADJ, scales the neighbour temperature
  double error_adjust;           // ERR_ADJ, scales energy differences in acceptance
  double initial_temperature;    // T0
  std::uint64_t initial_step;    // K0, the step a (re-)anneal starts from

  static constexpr AnnealingParameters online() { return {0.24, 0.54, 2, 3, 1, 1e-2, 10, 100}; }
  static constexpr AnnealingParameters strict() { return {0.72, 0.22, 2, 2, 1, 1, 10, 0}; }
  static constexpr AnnealingParameters modified() { return {2.38, 2.38, 8, 8, 1e-3, 0.1, 1e3, 0}; }
  static constexpr AnnealingParameters reference_default() {
    return {7, 7, 8, 8, 1, 1e-6, 1e6, 30000};
  }
};

double neighbour_temperature(const AnnealingParameters& parameters, std::uint64_t step);
double acceptance_temperature(const AnnealingParameters& parameters, std::uint64_t step);

// Ingber's generating function: maps u in [0,1) to a jump y in (-1, 1) whose
// spread shrinks with the temperature (fat-tailed, so long jumps stay possible).
double ingber_jump(double uniform01, double temperature);

}  // namespace planner::search
