// Counts heap allocations (every malloc-family call in the process, which
// includes operator new and C libraries such as ODE), so tests can prove that
// a real-time path allocates nothing (DESIGN.md §5). Linked into every test
// binary.
#pragma once

#include <cstdint>

namespace test_support {

// Allocations by any thread since the program started.
std::uint64_t allocation_count() noexcept;

// Allocations by the calling thread since it started.
std::uint64_t thread_allocation_count() noexcept;

// Counts allocations made by the calling thread while it is alive.
class AllocationScope {
 public:
  AllocationScope() noexcept : start_(thread_allocation_count()) {}
  std::uint64_t allocations() const noexcept { return thread_allocation_count() - start_; }

 private:
  std::uint64_t start_;
};

}  // namespace test_support
