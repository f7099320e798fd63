// handsim's per-thread malloc counter (handsim_allocation_counter.cpp).
#pragma once

#include <cstdint>

// malloc-family calls made by the calling thread so far. \note allocation-free
std::uint64_t handsim_thread_allocations() noexcept;
