// Percentiles and summary of a DurationHistogram.
#include "firmware/duration_histogram.hpp"

#include <algorithm>
#include <cmath>

namespace firmware {

std::int64_t DurationHistogram::percentile_ns(double fraction) const noexcept {
  if (count_ == 0) {
    return 0;
  }
  const auto needed = static_cast<std::uint64_t>(
      std::ceil(std::clamp(fraction, 0.0, 1.0) * static_cast<double>(count_)));
  std::uint64_t cumulative = 0;
  for (std::size_t bin = 0; bin < kBinCount; ++bin) {
    cumulative += bins_[bin];
    if (cumulative >= needed && cumulative > 0) {
      // Never report more than the true maximum.
      return std::min(static_cast<std::int64_t>(bin + 1) * bin_width_ns_, max_ns_);
    }
  }
  return max_ns_;
}

DurationSummary DurationHistogram::summary() const noexcept {
  DurationSummary result;
  result.count = count_;
  if (count_ == 0) {
    return result;
  }
  result.min_ns = min_ns_;
  result.max_ns = max_ns_;
  result.mean_ns = sum_ns_ / static_cast<double>(count_);
  result.p99_ns = percentile_ns(0.99);
  result.p999_ns = percentile_ns(0.999);
  return result;
}

}  // namespace firmware
