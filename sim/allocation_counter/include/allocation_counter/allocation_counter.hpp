// Counts heap allocations (every malloc-family call in the process, which
// includes operator new and C libraries such as ODE), so handsim's report and
// the tests can prove that a real-time path allocates nothing (DESIGN.md §5).
// An OBJECT library (hand_allocation_counter): linking it interposes malloc,
// so only executables link it, never the product's libraries.
#pragma once

#include <cstdint>

namespace allocation_counter {

// Allocations by any thread since the program started.
std::uint64_t allocation_count() noexcept;

// Allocations by the calling thread since it started. \note allocation-free
std::uint64_t thread_allocation_count() noexcept;

}  // namespace allocation_counter
