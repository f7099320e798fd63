// Every thread of the controller, in one table (DESIGN.md §4, after PX4's
// WorkQueueManager.hpp): name, scheduling policy, priority, CPU, stack size.
// The configuration may override any field (threads.<name>.* in the YAML).
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string_view>

namespace firmware {

enum class ThreadRole : std::uint8_t { rt_loop, planner_stage1, planner_stage2_tester, logger };
inline constexpr std::size_t kThreadRoleCount = 4;

enum class SchedulingPolicy : std::uint8_t { fifo, other };

struct ThreadSpec {
  std::string_view name;  // also the pthread name (at most 15 characters)
  SchedulingPolicy policy = SchedulingPolicy::other;
  int priority = 0;  // SCHED_FIFO 1..99; ignored for other
  int cpu = -1;      // pinned CPU, or -1 for any
  std::size_t stack_bytes = 0;
};

using ThreadTable = std::array<ThreadSpec, kThreadRoleCount>;

// Indexed by ThreadRole. The RT loop sits above the kernel's threaded IRQ
// handlers' default 50 (so CAN interrupts cannot delay it), the planner runs on
// the other core at normal priority so it can never starve the loop.
inline constexpr ThreadTable kDefaultThreadTable{{
    {"hand-rt", SchedulingPolicy::fifo, 80, 0, 256 * 1024},
    {"hand-plan1", SchedulingPolicy::other, 0, 1, 1024 * 1024},
    {"hand-plan2", SchedulingPolicy::other, 0, 1, 1024 * 1024},
    {"hand-log", SchedulingPolicy::other, 0, -1, 256 * 1024},
}};

constexpr const ThreadSpec& thread_spec(const ThreadTable& table, ThreadRole role) noexcept {
  return table[static_cast<std::size_t>(role)];
}

constexpr std::optional<ThreadRole> thread_role_from_key(std::string_view key) noexcept {
  if (key == "rt_loop")
    return ThreadRole::rt_loop;
  if (key == "planner_stage1")
    return ThreadRole::planner_stage1;
  if (key == "planner_stage2_tester")
    return ThreadRole::planner_stage2_tester;
  if (key == "logger")
    return ThreadRole::logger;
  return std::nullopt;
}

}  // namespace firmware
