// LatestValueBox: single-threaded semantics.
#include "planner/core/latest_value_box.hpp"

#include <gtest/gtest.h>

#include <cstdint>

#include "test_support/allocation_counter.hpp"

namespace {

struct Sample {
  std::uint64_t sequence = 0;
  double value = 0.0;
};

TEST(LatestValueBox, IsEmptyBeforeTheFirstPublish) {
  planner::LatestValueBox<Sample> box;
  EXPECT_FALSE(box.has_new());
  EXPECT_EQ(box.read(), nullptr);
}

TEST(LatestValueBox, ReadReturnsTheNewestOfSeveralWrites) {
  planner::LatestValueBox<Sample> box;
  box.write({1, 1.5});
  box.write({2, 2.5});
  box.write({3, 3.5});
  EXPECT_TRUE(box.has_new());
  const Sample* newest = box.read();
  ASSERT_NE(newest, nullptr);
  EXPECT_EQ(newest->sequence, 3U);
  EXPECT_DOUBLE_EQ(newest->value, 3.5);
  EXPECT_FALSE(box.has_new());
}

TEST(LatestValueBox, KeepsTheLastValueWhenNothingNewArrives) {
  planner::LatestValueBox<Sample> box;
  box.write({7, 0.0});
  ASSERT_NE(box.read(), nullptr);
  const Sample* again = box.read();
  ASSERT_NE(again, nullptr);
  EXPECT_EQ(again->sequence, 7U);
}

TEST(LatestValueBox, WriterSlotFilledInPlaceIsPublished) {
  planner::LatestValueBox<Sample> box;
  box.writer_slot() = {11, 4.0};
  box.publish();
  const Sample* newest = box.read();
  ASSERT_NE(newest, nullptr);
  EXPECT_EQ(newest->sequence, 11U);
}

TEST(LatestValueBox, ValueReadStaysUnchangedWhileTheWriterContinues) {
  planner::LatestValueBox<Sample> box;
  box.write({1, 1.0});
  const Sample* held = box.read();
  ASSERT_NE(held, nullptr);
  for (std::uint64_t sequence = 2; sequence < 10; ++sequence) {
    box.write({sequence, static_cast<double>(sequence)});
  }
  EXPECT_EQ(held->sequence, 1U);  // the reader's slot is never written
  const Sample* newest = box.read();
  ASSERT_NE(newest, nullptr);
  EXPECT_EQ(newest->sequence, 9U);
}

TEST(LatestValueBox, WriteAndReadDoNotAllocate) {
  planner::LatestValueBox<Sample> box;
  test_support::AllocationScope scope;
  for (std::uint64_t sequence = 0; sequence < 1000; ++sequence) {
    box.write({sequence, 0.0});
    (void)box.read();
  }
  EXPECT_EQ(scope.allocations(), 0U);
}

}  // namespace
