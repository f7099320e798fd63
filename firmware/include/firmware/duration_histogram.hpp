// Fixed-size histogram of durations with exact min/mean/max and percentiles
// read from the bins (resolution: one bin). No allocation: the RT loop
// records into it every cycle.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>

namespace firmware {

struct DurationSummary {
  std::uint64_t count = 0;
  std::int64_t min_ns = 0;
  double mean_ns = 0.0;
  std::int64_t max_ns = 0;
  std::int64_t p99_ns = 0;   // upper edge of the bin holding the 99th percentile
  std::int64_t p999_ns = 0;  // same for 99.9 %; max_ns when it falls past the last bin
};

class DurationHistogram {
 public:
  static constexpr std::size_t kBinCount = 8192;

  // Bins of bin_width_ns cover [0, kBinCount * bin_width_ns); longer durations
  // land in an overflow bin (their exact maximum is still kept).
  explicit DurationHistogram(std::int64_t bin_width_ns) noexcept : bin_width_ns_(bin_width_ns) {}

  // \note real-time safe
  void record(std::int64_t duration_ns) noexcept {
    if (duration_ns < 0) {
      duration_ns = 0;
    }
    if (count_ == 0 || duration_ns < min_ns_)
      min_ns_ = duration_ns;
    if (count_ == 0 || duration_ns > max_ns_)
      max_ns_ = duration_ns;
    ++count_;
    sum_ns_ += static_cast<double>(duration_ns);
    const auto bin = static_cast<std::size_t>(duration_ns / bin_width_ns_);
    if (bin < kBinCount) {
      ++bins_[bin];
    } else {
      ++overflow_;
    }
  }

  void reset() noexcept { *this = DurationHistogram(bin_width_ns_); }

  std::uint64_t count() const noexcept { return count_; }
  std::int64_t max_ns() const noexcept { return max_ns_; }
  std::int64_t bin_width_ns() const noexcept { return bin_width_ns_; }
  // Durations in [index, index + 1) bin widths; index < kBinCount.
  std::uint64_t bin_count(std::size_t index) const noexcept { return bins_[index]; }
  std::uint64_t overflow_count() const noexcept { return overflow_; }

  // Upper edge of the bin where the cumulative count reaches fraction (0..1).
  // Walks all bins: call from the report, not every cycle.
  std::int64_t percentile_ns(double fraction) const noexcept;

  DurationSummary summary() const noexcept;

 private:
  std::int64_t bin_width_ns_;
  std::array<std::uint32_t, kBinCount> bins_{};
  std::uint64_t overflow_ = 0;
  std::uint64_t count_ = 0;
  double sum_ns_ = 0.0;
  std::int64_t min_ns_ = 0;
  std::int64_t max_ns_ = 0;
};

}  // namespace firmware
