// Lock-free log ring: fixed-size records (time, event code, a few numbers)
// pushed by the RT loop and the control thread, drained and formatted by the
// logger thread. Nothing is formatted or allocated on the push side.
#pragma once

#include <array>
#include <atomic>
#include <boost/lockfree/queue.hpp>
#include <cstddef>
#include <cstdint>
#include <span>

#include "firmware/log_event.hpp"
#include "hal/clock.hpp"

namespace firmware {

struct LogRecord {
  hal::TimeNs time_ns = 0;
  LogEvent event = LogEvent::lifecycle_transition;
  std::array<double, 3> args{};
};

class LogRing {
 public:
  static constexpr std::size_t kCapacity = 4096;

  // Any thread. Returns false (and counts the drop) when the ring is full:
  // the RT path never waits for the logger. Lock-free (Boost.Lockfree queue
  // with compile-time capacity: no allocation); a push retries its CAS only
  // while another producer pushes at the same instant.
  // \note real-time safe
  bool push(hal::TimeNs time_ns, LogEvent event, double arg0 = 0, double arg1 = 0,
            double arg2 = 0) noexcept {
    const LogRecord record{time_ns, event, {arg0, arg1, arg2}};
    if (queue_.bounded_push(record)) {
      return true;
    }
    dropped_.fetch_add(1, std::memory_order_relaxed);
    return false;
  }

  // Logger thread only (single consumer). Moves up to out.size() records
  // into out, oldest first; returns how many.
  std::size_t drain(std::span<LogRecord> out) noexcept {
    std::size_t count = 0;
    while (count < out.size() && queue_.pop(out[count])) {
      ++count;
    }
    return count;
  }

  // Any thread.
  std::uint64_t dropped() const noexcept { return dropped_.load(std::memory_order_relaxed); }

 private:
  boost::lockfree::queue<LogRecord, boost::lockfree::capacity<kCapacity>> queue_;
  std::atomic<std::uint64_t> dropped_{0};
};

// Logger thread: one line of text for a record ("12.345678 tracker_lost
// silent_s=0.12"), written into buffer (always NUL-terminated). Returns the
// length written.
std::size_t format_log_record(const LogRecord& record, std::span<char> buffer) noexcept;

}  // namespace firmware
