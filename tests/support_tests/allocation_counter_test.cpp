#include "test_support/allocation_counter.hpp"

#include <gtest/gtest.h>

#include <cstdlib>
#include <memory>
#include <vector>

TEST(AllocationCounter, CountsOperatorNew) {
  test_support::AllocationScope scope;
  auto value = std::make_unique<int>(42);
  EXPECT_EQ(*value, 42);
  EXPECT_GE(scope.allocations(), 1u);
}

TEST(AllocationCounter, CountsMalloc) {
  test_support::AllocationScope scope;
  void* volatile memory = std::malloc(64);
  std::free(memory);
  EXPECT_GE(scope.allocations(), 1u);
}

TEST(AllocationCounter, ReportsZeroForAllocationFreeCode) {
  std::vector<int> values(16, 1);
  test_support::AllocationScope scope;
  int sum = 0;
  for (int value : values) {
    sum += value;
  }
  EXPECT_EQ(sum, 16);
  EXPECT_EQ(scope.allocations(), 0u);
}
