// The logger thread (thread table role `logger`, the lowest priority): drains
// the LogRing every drain period, formats each record into a line for a
// LogSink, flushes the sink as soon as it drained a fault record and when it
// stops, and writes a line whenever records were lost to a full ring. The
// RT path only pushes into the ring and never waits for this thread.
#pragma once

#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <mutex>
#include <string_view>

#include "firmware/log_ring.hpp"
#include "firmware/realtime_setup.hpp"
#include "firmware/thread_table.hpp"
#include "hal/clock.hpp"

namespace firmware {

// Where the logger's lines go (stderr, a file, a test's list).
class LogSink {
 public:
  virtual ~LogSink() = default;
  // Logger thread. line is the formatted record, valid for the call only.
  virtual void write(const LogRecord& record, std::string_view line) = 0;
  // Logger thread: what was written must reach its destination now.
  virtual void flush() = 0;
};

// A lifecycle move to fault, an actuator fault or a blown overrun budget: the
// records a post-mortem needs even if the process dies right after.
bool is_fault_record(const LogRecord& record) noexcept;

struct LoggerCounters {
  std::uint64_t records_written = 0;
  std::uint64_t drains = 0;         // wake-ups that found records
  std::uint64_t dropped_seen = 0;   // records the ring refused, as last reported
  std::uint64_t fault_flushes = 0;  // flushes caused by a fault record
};

class LoggerThread {
 public:
  static constexpr hal::TimeNs kDefaultDrainPeriod_ns = 20'000'000;  // 50 Hz

  // Configuration time; ring, sink and clock must outlive the logger.
  LoggerThread(LogRing& ring, LogSink& sink, const hal::Clock& clock,
               hal::TimeNs drain_period_ns = kDefaultDrainPeriod_ns) noexcept;
  ~LoggerThread();
  LoggerThread(const LoggerThread&) = delete;
  LoggerThread& operator=(const LoggerThread&) = delete;

  // Control thread. Starts the thread with its table entry (SpecifiedThread:
  // a refusal is reported; without best_effort nothing starts, and stop()
  // still drains on the caller's thread).
  bool start(const ThreadSpec& spec, bool best_effort, RtSetupReport& report);

  // Control thread. Wakes the logger, joins it, then drains what is left
  // and flushes: every record pushed before stop() is written. Idempotent.
  void stop();

  // Any thread; accurate from the control thread after stop().
  LoggerCounters counters() const noexcept;

 private:
  void run();
  // Single consumer: the logger thread, or the control thread after join.
  void drain_all();

  LogRing& ring_;
  LogSink& sink_;
  const hal::Clock& clock_;
  hal::TimeNs drain_period_ns_;
  std::mutex wake_mutex_;
  std::condition_variable wake_;
  bool stop_requested_ = false;  // guarded by wake_mutex_
  std::atomic<std::uint64_t> records_written_{0};
  std::atomic<std::uint64_t> drains_{0};
  std::atomic<std::uint64_t> dropped_seen_{0};
  std::atomic<std::uint64_t> fault_flushes_{0};
  SpecifiedThread thread_;
};

}  // namespace firmware
