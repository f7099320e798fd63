// The allocation counter (sim/allocation_counter) as the tests use it: every
// test binary links it, so tests can prove that a real-time path allocates
// nothing (DESIGN.md §5).
#pragma once

#include <cstdint>

#include "allocation_counter/allocation_counter.hpp"

namespace test_support {

using allocation_counter::allocation_count;
using allocation_counter::thread_allocation_count;

// Counts allocations made by the calling thread while it is alive.
class AllocationScope {
 public:
  AllocationScope() noexcept : start_(thread_allocation_count()) {}
  std::uint64_t allocations() const noexcept { return thread_allocation_count() - start_; }

 private:
  std::uint64_t start_;
};

}  // namespace test_support
