#include "planner/search/annealing_schedule.hpp"

#include <algorithm>
#include <cmath>

namespace planner::search {

namespace {

double cooled(double initial_temperature, double cooling, double dimensions, std::uint64_t step) {
  return initial_temperature *
         std::exp(-cooling * std::pow(static_cast<double>(step), 1.0 / dimensions));
}

}  // namespace

double neighbour_temperature(const AnnealingParameters& parameters, std::uint64_t step) {
  return parameters.neighbour_adjust * cooled(parameters.initial_temperature,
                                              parameters.neighbour_cooling,
                                              parameters.neighbour_dimensions, step);
}

double acceptance_temperature(const AnnealingParameters& parameters, std::uint64_t step) {
  return cooled(parameters.initial_temperature, parameters.acceptance_cooling,
                parameters.acceptance_dimensions, step);
}

double ingber_jump(double uniform01, double temperature) {
  // Below ~1e-12 the jump is already far under any variable's resolution;
  // the floor keeps 1/T finite.
  temperature = std::max(temperature, 1e-12);
  const double centred = 2.0 * uniform01 - 1.0;
  const double sign = centred < 0.0 ? -1.0 : 1.0;
  return sign * temperature * (std::pow(1.0 + 1.0 / temperature, std::abs(centred)) - 1.0);
}

}  // namespace planner::search
