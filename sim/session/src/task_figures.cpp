// The task figures: Wilson interval, quantiles with failures, sums; see
// task_completion.hpp.
#include <algorithm>
#include <cmath>
#include <vector>

#include "sim/task_completion.hpp"

namespace sim {

WilsonInterval wilson_interval(std::uint32_t successes, std::uint32_t trials, double z) noexcept {
  if (trials == 0) {
    return {0.0, 1.0};
  }
  const double n = trials;
  const double p = successes / n;
  const double z2 = z * z;
  const double centre = (p + z2 / (2.0 * n)) / (1.0 + z2 / n);
  const double half = z * std::sqrt(p * (1.0 - p) / n + z2 / (4.0 * n * n)) / (1.0 + z2 / n);
  return {std::max(0.0, centre - half), std::min(1.0, centre + half)};
}

std::optional<double> time_to_hold_quantile(std::span<const TaskOutcome> outcomes,
                                            double fraction) {
  if (outcomes.empty()) {
    return std::nullopt;
  }
  std::vector<double> times;
  for (const TaskOutcome& outcome : outcomes) {
    if (outcome.succeeded()) {
      times.push_back(*outcome.time_to_hold_s);
    }
  }
  std::sort(times.begin(), times.end());
  // Nearest rank: the smallest time with at least fraction of all sessions
  // at or below it.
  const auto rank =
      static_cast<std::size_t>(std::ceil(fraction * static_cast<double>(outcomes.size()) - 1e-9));
  const std::size_t index = std::max<std::size_t>(rank, 1) - 1;
  if (index >= times.size()) {
    return std::nullopt;
  }
  return times[index];
}

TaskFigures task_figures(std::span<const TaskOutcome> outcomes) {
  TaskFigures figures;
  figures.sessions = static_cast<std::uint32_t>(outcomes.size());
  for (const TaskOutcome& outcome : outcomes) {
    figures.successes += outcome.succeeded() ? 1U : 0U;
    figures.retries += outcome.retries;
    figures.slips += outcome.slips;
  }
  if (figures.sessions > 0) {
    figures.success_rate = static_cast<double>(figures.successes) / figures.sessions;
    figures.mean_retries = static_cast<double>(figures.retries) / figures.sessions;
  }
  figures.success_interval = wilson_interval(figures.successes, figures.sessions);
  figures.median_time_to_hold_s = time_to_hold_quantile(outcomes, 0.5);
  figures.p90_time_to_hold_s = time_to_hold_quantile(outcomes, 0.9);
  return figures;
}

}  // namespace sim
