// Small pieces the planner's benches share: a steady clock for the planner,
// the calling thread's CPU time, a nearest-rank quantile, the object list
// and the Wilson score interval of a rate. Not real-time code.
#pragma once

#include <time.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstddef>
#include <string>
#include <vector>

#include "planner/core/monotonic_clock.hpp"
#include "planner/models/object_set.hpp"

namespace planner::online {

class SteadyMonotonicClock final : public MonotonicClock {
 public:
  std::int64_t now_ns() const noexcept override {
    return std::chrono::duration_cast<std::chrono::nanoseconds>(
               std::chrono::steady_clock::now().time_since_epoch())
        .count();
  }
};

inline double thread_cpu_s() {
  timespec now{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &now);
  return static_cast<double>(now.tv_sec) + 1e-9 * static_cast<double>(now.tv_nsec);
}

// Nearest-rank quantile of a sorted copy; 0 for no values.
inline double quantile(std::vector<double> values, double q) {
  if (values.empty()) {
    return 0.0;
  }
  std::sort(values.begin(), values.end());
  const auto rank = static_cast<std::size_t>(std::ceil(q * static_cast<double>(values.size())));
  return values[std::clamp<std::size_t>(rank, 1, values.size()) - 1];
}

// The objects a bench was asked for, or every built-in one when none.
inline std::vector<std::string> objects_or_builtins(const std::vector<std::string>& asked) {
  if (!asked.empty()) {
    return asked;
  }
  std::vector<std::string> names;
  for (const models::BuiltinObjectInfo& info : models::builtin_objects()) {
    names.push_back(info.name);
  }
  return names;
}

struct WilsonInterval {
  double rate = 0.0;
  double low = 0.0;
  double high = 1.0;
};

// 95 % Wilson score interval of successes / trials (0 in [0, 1] for none).
inline WilsonInterval wilson_interval(std::size_t successes, std::size_t trials) noexcept {
  if (trials == 0) {
    return {};
  }
  constexpr double z = 1.959963984540054;
  const double n = static_cast<double>(trials);
  const double p = static_cast<double>(successes) / n;
  const double denominator = 1.0 + z * z / n;
  const double center = (p + z * z / (2.0 * n)) / denominator;
  const double half = z * std::sqrt(p * (1.0 - p) / n + z * z / (4.0 * n * n)) / denominator;
  return {p, std::max(0.0, center - half), std::min(1.0, center + half)};
}

}  // namespace planner::online
