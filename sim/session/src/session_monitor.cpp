// RSS and throughput sampling; see session_monitor.hpp.
#include "sim/session_monitor.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>

namespace sim {

std::optional<double> resident_kib() noexcept {
  // statm: "size resident shared text lib data dt" in pages.
  const int fd = ::open("/proc/self/statm", O_RDONLY | O_CLOEXEC);
  if (fd < 0) {
    return std::nullopt;
  }
  char text[128] = {};
  const ssize_t size = ::read(fd, text, sizeof text - 1);
  ::close(fd);
  if (size <= 0) {
    return std::nullopt;
  }
  char* end = nullptr;
  (void)std::strtoull(text, &end, 10);  // size
  const unsigned long long resident_pages = std::strtoull(end, nullptr, 10);
  const long page_bytes = ::sysconf(_SC_PAGESIZE);
  return static_cast<double>(resident_pages) * static_cast<double>(page_bytes) / 1024.0;
}

SessionMonitor::SessionMonitor(double max_seconds, double warm_up_s)
    : capacity_(static_cast<std::size_t>(std::max(0.0, std::ceil(max_seconds))) + 2) {
  figures_.warm_up_s = warm_up_s;
  figures_.memory.reserve(capacity_);
  figures_.closings_per_minute.reserve(capacity_ / 60 + 2);
}

void SessionMonitor::tick(double armed_s, std::uint64_t planner_closings) noexcept {
  if (!due(armed_s)) {
    return;
  }
  next_sample_s_ = std::floor(armed_s) + 1.0;
  if (const std::optional<double> rss = resident_kib()) {
    figures_.memory.push_back({armed_s, *rss});
    if (!rss_at_warm_up_kib_ && armed_s >= figures_.warm_up_s) {
      rss_at_warm_up_kib_ = *rss;
    }
    if (rss_at_warm_up_kib_) {
      figures_.rss_growth_after_warm_up_kib = std::max(
          figures_.rss_growth_after_warm_up_kib.value_or(0.0), *rss - *rss_at_warm_up_kib_);
    }
  }
  const auto minutes = static_cast<std::size_t>(armed_s / 60.0);
  if (minutes > minutes_done_ &&
      figures_.closings_per_minute.size() < figures_.closings_per_minute.capacity()) {
    figures_.closings_per_minute.push_back(planner_closings - closings_at_minute_start_);
    closings_at_minute_start_ = planner_closings;
    minutes_done_ = minutes;
  }
}

}  // namespace sim
