// What a long session samples on the world thread, once per second: the
// process's resident memory (/proc/self/statm, read with plain open/read
// into a stack buffer) and the planner's closings, for the soak's
// "flat memory, flat throughput" figures. Fixed capacity, no allocation
// after construction.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <vector>

#include "hal/clock.hpp"

namespace sim {

struct MemorySample {
  double at_s = 0.0;  // from arming
  double rss_kib = 0.0;
};

struct SessionMonitorFigures {
  std::vector<MemorySample> memory;                // one per second
  std::vector<std::uint64_t> closings_per_minute;  // the planner's, by whole minute
  // The largest RSS minus the RSS at warm_up_s (nullopt: not reached).
  std::optional<double> rss_growth_after_warm_up_kib;
  double warm_up_s = 60.0;
};

// The resident set size of this process now, or nullopt (no /proc).
std::optional<double> resident_kib() noexcept;

class SessionMonitor {
 public:
  // Capacity: max_seconds samples; warm_up_s: where the growth is counted from.
  SessionMonitor(double max_seconds, double warm_up_s);

  // True when a new second has begun since the last sample.
  bool due(double armed_s) const noexcept {
    return armed_s >= next_sample_s_ && figures_.memory.size() < capacity_;
  }
  // World thread, when due(): one sample.
  void tick(double armed_s, std::uint64_t planner_closings) noexcept;

  const SessionMonitorFigures& figures() const noexcept { return figures_; }

 private:
  SessionMonitorFigures figures_;
  std::size_t capacity_;
  double next_sample_s_ = 0.0;
  std::uint64_t closings_at_minute_start_ = 0;
  std::size_t minutes_done_ = 0;
  std::optional<double> rss_at_warm_up_kib_;
};

}  // namespace sim
