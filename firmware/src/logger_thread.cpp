// The logger thread: periodic drain of the log ring into a sink.
#include "firmware/logger_thread.hpp"

#include <array>
#include <chrono>

#include "firmware/lifecycle.hpp"

namespace firmware {

bool is_fault_record(const LogRecord& record) noexcept {
  switch (record.event) {
    case LogEvent::lifecycle_transition:
      return static_cast<LifecycleState>(static_cast<int>(record.args[1])) == LifecycleState::fault;
    case LogEvent::actuator_fault:
    case LogEvent::overrun_budget_exceeded:
      return true;
    default:
      return false;
  }
}

LoggerThread::LoggerThread(LogRing& ring, LogSink& sink, const hal::Clock& clock,
                           hal::TimeNs drain_period_ns) noexcept
    : ring_(ring), sink_(sink), clock_(clock), drain_period_ns_(drain_period_ns) {}

LoggerThread::~LoggerThread() {
  stop();
}

bool LoggerThread::start(const ThreadSpec& spec, bool best_effort, RtSetupReport& report) {
  {
    const std::lock_guard lock(wake_mutex_);
    stop_requested_ = false;
  }
  return thread_.start(
      spec, best_effort, [this] { run(); }, report);
}

void LoggerThread::stop() {
  {
    const std::lock_guard lock(wake_mutex_);
    stop_requested_ = true;
  }
  wake_.notify_all();
  thread_.join();
  // The thread is gone (or never ran): the caller is the single consumer now.
  drain_all();
  sink_.flush();
}

LoggerCounters LoggerThread::counters() const noexcept {
  return {records_written_.load(std::memory_order_relaxed), drains_.load(std::memory_order_relaxed),
          dropped_seen_.load(std::memory_order_relaxed),
          fault_flushes_.load(std::memory_order_relaxed)};
}

void LoggerThread::run() {
  std::unique_lock lock(wake_mutex_);
  while (!stop_requested_) {
    lock.unlock();
    drain_all();
    lock.lock();
    wake_.wait_for(lock, std::chrono::nanoseconds(drain_period_ns_),
                   [this] { return stop_requested_; });
  }
  // stop() drains the rest after the join.
}

void LoggerThread::drain_all() {
  std::array<LogRecord, 64> records{};
  std::array<char, 192> line{};
  bool drained_any = false;
  bool saw_fault = false;
  for (std::size_t count = ring_.drain(records); count > 0; count = ring_.drain(records)) {
    drained_any = true;
    for (std::size_t index = 0; index < count; ++index) {
      const std::size_t length = format_log_record(records[index], line);
      sink_.write(records[index], std::string_view(line.data(), length));
      saw_fault = saw_fault || is_fault_record(records[index]);
    }
    records_written_.fetch_add(count, std::memory_order_relaxed);
  }
  // Drops are reported once per drain as a record of their own, so the log
  // shows where the gap is.
  const std::uint64_t dropped = ring_.dropped();
  const std::uint64_t reported = dropped_seen_.load(std::memory_order_relaxed);
  if (dropped > reported) {
    const LogRecord gap{clock_.now_ns(),
                        LogEvent::log_records_dropped,
                        {static_cast<double>(dropped - reported), static_cast<double>(dropped), 0}};
    const std::size_t length = format_log_record(gap, line);
    sink_.write(gap, std::string_view(line.data(), length));
    dropped_seen_.store(dropped, std::memory_order_relaxed);
  }
  if (drained_any) {
    drains_.fetch_add(1, std::memory_order_relaxed);
  }
  if (saw_fault) {
    sink_.flush();
    fault_flushes_.fetch_add(1, std::memory_order_relaxed);
  }
}

}  // namespace firmware
