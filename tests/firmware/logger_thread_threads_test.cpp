// The logger thread drains the log ring while producers push: every record
// pushed before stop() is written in order, a full ring's losses become a
// log line, a fault record is flushed at once, and a logger whose thread was
// refused still writes everything when stopped.
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "drivers/linux/posix_clock.hpp"
#include "firmware/lifecycle.hpp"
#include "firmware/logger_thread.hpp"

namespace {

using namespace std::chrono_literals;

constexpr firmware::ThreadSpec kLoggerSpec{"test-log", firmware::SchedulingPolicy::other, 0, -1,
                                           256 * 1024};

// Written by the logger thread, read by the test while it runs.
class RecordingSink final : public firmware::LogSink {
 public:
  void write(const firmware::LogRecord& record, std::string_view line) override {
    const std::lock_guard lock(mutex_);
    records_.push_back(record);
    lines_.emplace_back(line);
  }
  void flush() override {
    const std::lock_guard lock(mutex_);
    ++flushes_;
    records_at_last_flush_ = records_.size();
  }
  std::vector<firmware::LogRecord> records() const {
    const std::lock_guard lock(mutex_);
    return records_;
  }
  std::vector<std::string> lines() const {
    const std::lock_guard lock(mutex_);
    return lines_;
  }
  std::size_t records_at_last_flush() const {
    const std::lock_guard lock(mutex_);
    return records_at_last_flush_;
  }

 private:
  mutable std::mutex mutex_;
  std::vector<firmware::LogRecord> records_;
  std::vector<std::string> lines_;
  std::size_t flushes_ = 0;
  std::size_t records_at_last_flush_ = 0;
};

// Polls until done() or a generous deadline (a loaded CI machine).
template <typename Done>
bool eventually(Done&& done) {
  const auto deadline = std::chrono::steady_clock::now() + 5s;
  while (!done()) {
    if (std::chrono::steady_clock::now() > deadline) {
      return false;
    }
    std::this_thread::sleep_for(1ms);
  }
  return true;
}

class LoggerThread : public ::testing::Test {
 protected:
  drivers::PosixClock clock;
  std::unique_ptr<firmware::LogRing> ring = std::make_unique<firmware::LogRing>();
  RecordingSink sink;
  firmware::RtSetupReport report;
};

TEST_F(LoggerThread, EveryRecordPushedBeforeStopIsWrittenInOrder) {
  firmware::LoggerThread logger(*ring, sink, clock, 1'000'000);
  ASSERT_TRUE(logger.start(kLoggerSpec, false, report));
  constexpr int kRecords = 20'000;  // several ring capacities: the logger must keep up
  std::thread producer([&] {
    for (int index = 0; index < kRecords; ++index) {
      while (!ring->push(clock.now_ns(), firmware::LogEvent::solution_selected, index)) {
        std::this_thread::yield();  // the test's producer waits; the RT loop would not
      }
    }
  });
  producer.join();
  logger.stop();

  // A full ring refuses the producer's first tries (each counted as a drop,
  // reported in log_records_dropped lines); nothing else may appear.
  int expected = 0;
  for (const firmware::LogRecord& record : sink.records()) {
    if (record.event == firmware::LogEvent::solution_selected) {
      EXPECT_EQ(record.args[0], expected++);
    } else {
      EXPECT_EQ(record.event, firmware::LogEvent::log_records_dropped);
    }
  }
  EXPECT_EQ(expected, kRecords);
  EXPECT_EQ(logger.counters().records_written, static_cast<std::uint64_t>(kRecords));
}

TEST_F(LoggerThread, DrainsWhileRunningWithoutWaitingForStop) {
  firmware::LoggerThread logger(*ring, sink, clock, 1'000'000);
  ASSERT_TRUE(logger.start(kLoggerSpec, false, report));
  ring->push(clock.now_ns(), firmware::LogEvent::tracker_lost, 0.12);
  EXPECT_TRUE(eventually([&] { return sink.records().size() == 1; }));
  ASSERT_EQ(sink.lines().size(), 1U);
  EXPECT_NE(sink.lines()[0].find("tracker_lost"), std::string::npos) << sink.lines()[0];
}

TEST_F(LoggerThread, AFullRingsLossesBecomeALogLine) {
  for (std::size_t index = 0; index < firmware::LogRing::kCapacity + 10; ++index) {
    ring->push(clock.now_ns(), firmware::LogEvent::solution_selected, static_cast<double>(index));
  }
  ASSERT_EQ(ring->dropped(), 10U);
  firmware::LoggerThread logger(*ring, sink, clock);
  ASSERT_TRUE(logger.start(kLoggerSpec, false, report));
  logger.stop();
  const std::vector<std::string> lines = sink.lines();
  ASSERT_EQ(lines.size(), firmware::LogRing::kCapacity + 1);
  EXPECT_NE(lines.back().find("log_records_dropped dropped=10 total=10"), std::string::npos)
      << lines.back();
  EXPECT_EQ(logger.counters().dropped_seen, 10U);
}

TEST_F(LoggerThread, AFaultRecordIsFlushedAtOnce) {
  // The flush comes with the drain that found the record, not at stop().
  firmware::LoggerThread logger(*ring, sink, clock, 20'000'000);
  ASSERT_TRUE(logger.start(kLoggerSpec, false, report));
  ring->push(clock.now_ns(), firmware::LogEvent::lifecycle_transition,
             static_cast<double>(firmware::LifecycleState::armed),
             static_cast<double>(firmware::LifecycleState::fault),
             static_cast<double>(firmware::TransitionReason::actuator_bus_fault));
  EXPECT_TRUE(eventually([&] { return sink.records_at_last_flush() == 1; }));
  EXPECT_EQ(logger.counters().fault_flushes, 1U);
}

TEST_F(LoggerThread, ARefusedThreadStillWritesEverythingAtStop) {
  constexpr firmware::ThreadSpec kImpossible{"test-log", firmware::SchedulingPolicy::other, 0, 1023,
                                             256 * 1024};
  firmware::LoggerThread logger(*ring, sink, clock);
  EXPECT_FALSE(logger.start(kImpossible, false, report));
  EXPECT_FALSE(report.ok());
  ring->push(clock.now_ns(), firmware::LogEvent::planner_stalled, 1.5);
  logger.stop();
  EXPECT_EQ(sink.records().size(), 1U);
  EXPECT_EQ(sink.records_at_last_flush(), 1U);
}

TEST(LogFaultRecords, FaultsAreTransitionsToFaultActuatorFaultsAndBlownOverrunBudgets) {
  using firmware::LifecycleState;
  using firmware::LogEvent;
  auto transition = [](LifecycleState to) {
    return firmware::LogRecord{
        0,
        LogEvent::lifecycle_transition,
        {static_cast<double>(LifecycleState::armed), static_cast<double>(to), 0}};
  };
  EXPECT_TRUE(firmware::is_fault_record(transition(LifecycleState::fault)));
  EXPECT_FALSE(firmware::is_fault_record(transition(LifecycleState::shut_down)));
  EXPECT_TRUE(firmware::is_fault_record({0, LogEvent::actuator_fault, {}}));
  EXPECT_TRUE(firmware::is_fault_record({0, LogEvent::overrun_budget_exceeded, {}}));
  EXPECT_FALSE(firmware::is_fault_record({0, LogEvent::tracker_lost, {}}));
}

}  // namespace
