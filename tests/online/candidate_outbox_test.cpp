// CandidateOutbox: stage 1's sorted buffer that drops the worst when full.
#include "planner/online/candidate_outbox.hpp"

#include <gtest/gtest.h>

#include "test_support/allocation_counter.hpp"

namespace {

using planner::online::CandidateOutbox;
using planner::online::CandidatePreGrasp;

CandidatePreGrasp candidate(double energy, std::uint64_t id) {
  CandidatePreGrasp c;
  c.energy = energy;
  c.id = id;
  return c;
}

TEST(CandidateOutbox, PopsBestFirst) {
  CandidateOutbox outbox(4);
  outbox.push(candidate(-0.1, 1));
  outbox.push(candidate(-0.9, 2));
  outbox.push(candidate(-0.5, 3));
  CandidatePreGrasp best;
  ASSERT_TRUE(outbox.pop_best(best));
  EXPECT_EQ(best.id, 2u);
  ASSERT_TRUE(outbox.pop_best(best));
  EXPECT_EQ(best.id, 3u);
  ASSERT_TRUE(outbox.pop_best(best));
  EXPECT_EQ(best.id, 1u);
  EXPECT_FALSE(outbox.pop_best(best));
}

TEST(CandidateOutbox, FullBufferDropsTheWorstAndCountsIt) {
  CandidateOutbox outbox(2);
  outbox.push(candidate(-0.5, 1));
  outbox.push(candidate(-0.2, 2));
  outbox.push(candidate(-0.9, 3));  // evicts id 2
  outbox.push(candidate(0.3, 4));   // itself the worst: dropped
  EXPECT_EQ(outbox.size(), 2u);
  EXPECT_EQ(outbox.dropped(), 2u);
  EXPECT_EQ(outbox[0].id, 3u);
  EXPECT_EQ(outbox[1].id, 1u);
}

TEST(CandidateOutbox, PushAndPopAllocateNothing) {
  CandidateOutbox outbox(8);
  test_support::AllocationScope scope;
  CandidatePreGrasp best;
  for (std::uint64_t i = 0; i < 100; ++i) {
    outbox.push(candidate(static_cast<double>(i % 7) - 3.0, i));
    if (i % 3 == 0) {
      outbox.pop_best(best);
    }
  }
  EXPECT_EQ(scope.allocations(), 0u);
}

}  // namespace
