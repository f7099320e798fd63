// LogRing and DurationHistogram: the RT-side recorders.
#include "firmware/log_ring.hpp"

#include <gtest/gtest.h>

#include <array>
#include <memory>

#include "firmware/duration_histogram.hpp"
#include "test_support/allocation_counter.hpp"

namespace {

TEST(LogRing, DrainsRecordsOldestFirst) {
  auto log = std::make_unique<firmware::LogRing>();
  log->push(1, firmware::LogEvent::tracker_lost, 0.25);
  log->push(2, firmware::LogEvent::tracker_recovered, 0.5);
  std::array<firmware::LogRecord, 8> out{};
  ASSERT_EQ(log->drain(out), 2U);
  EXPECT_EQ(out[0].event, firmware::LogEvent::tracker_lost);
  EXPECT_DOUBLE_EQ(out[0].args[0], 0.25);
  EXPECT_EQ(out[1].time_ns, 2);
  EXPECT_EQ(log->drain(out), 0U);
}

TEST(LogRing, CountsDropsWhenFullInsteadOfWaiting) {
  auto log = std::make_unique<firmware::LogRing>();
  for (std::size_t index = 0; index < firmware::LogRing::kCapacity + 10; ++index) {
    log->push(static_cast<hal::TimeNs>(index), firmware::LogEvent::command_received);
  }
  EXPECT_EQ(log->dropped(), 10U);
}

TEST(LogRing, PushDoesNotAllocate) {
  auto log = std::make_unique<firmware::LogRing>();
  test_support::AllocationScope scope;
  for (int index = 0; index < 1000; ++index) {
    log->push(index, firmware::LogEvent::planner_stalled, 1.0, 2.0, 3.0);
  }
  EXPECT_EQ(scope.allocations(), 0U);
}

TEST(LogRing, FormatsGenericRecords) {
  firmware::LogRecord record{2'500'000'000, firmware::LogEvent::planner_stalled, {1.5, 0, 0}};
  std::array<char, 80> line{};
  const std::size_t length = firmware::format_log_record(record, line);
  EXPECT_STREQ(line.data(), "2.500000 planner_stalled 1.5 0 0");
  EXPECT_EQ(length, 32U);
}

TEST(LogRing, FormattingTruncatesToTheBuffer) {
  firmware::LogRecord record{0, firmware::LogEvent::planner_stalled, {1.5, 0, 0}};
  std::array<char, 8> line{};
  EXPECT_EQ(firmware::format_log_record(record, line), 7U);
  EXPECT_EQ(line[7], '\0');
}

TEST(DurationHistogram, SummarisesMinMeanMaxAndPercentiles) {
  auto histogram = std::make_unique<firmware::DurationHistogram>(1'000);
  for (int index = 0; index < 999; ++index) {
    histogram->record(10'500);  // bin [10 us, 11 us)
  }
  histogram->record(500'000);
  const firmware::DurationSummary summary = histogram->summary();
  EXPECT_EQ(summary.count, 1000U);
  EXPECT_EQ(summary.min_ns, 10'500);
  EXPECT_EQ(summary.max_ns, 500'000);
  EXPECT_NEAR(summary.mean_ns, (999.0 * 10'500 + 500'000) / 1000.0, 1e-6);
  EXPECT_EQ(summary.p99_ns, 11'000);   // upper edge of the bin
  EXPECT_EQ(summary.p999_ns, 11'000);  // 999 of 1000 are in that bin
  EXPECT_EQ(histogram->percentile_ns(1.0), 500'000);
}

TEST(DurationHistogram, ValuesPastTheLastBinReportTheTrueMaximum) {
  auto histogram = std::make_unique<firmware::DurationHistogram>(100);
  histogram->record(50);
  histogram->record(10'000'000);  // far beyond 8192 * 100 ns
  EXPECT_EQ(histogram->percentile_ns(0.999), 10'000'000);
}

TEST(DurationHistogram, RecordDoesNotAllocate) {
  auto histogram = std::make_unique<firmware::DurationHistogram>(100);
  test_support::AllocationScope scope;
  for (int index = 0; index < 10'000; ++index) {
    histogram->record(index * 37);
  }
  EXPECT_EQ(scope.allocations(), 0U);
}

}  // namespace
