// Real-time set-up of the process and its threads (DESIGN.md §4): locked
// memory, pre-faulted stacks, CPU affinity, SCHED_FIFO. Each step reports
// what failed and why; the caller refuses to arm unless best-effort mode was
// asked for, and then the run report lists the failures.
#pragma once

#include <pthread.h>

#include <cstddef>
#include <functional>
#include <string>
#include <vector>

#include "firmware/thread_table.hpp"

namespace firmware {

struct RtSetupReport {
  std::vector<std::string> failures;  // one clear sentence per failed step
  // Optional tuning that did not apply (the loop still meets its deadline
  // without it, with more latency); never a reason to refuse arming.
  std::vector<std::string> notes;
  bool ok() const noexcept { return failures.empty(); }
};

// mlockall(MCL_CURRENT | MCL_FUTURE). Configuration time.
void lock_process_memory(RtSetupReport& report);

// Touches `bytes` of the calling thread's stack so later use cannot page-fault.
// Call at thread start, before the first real-time cycle.
void prefault_stack(std::size_t bytes) noexcept;

// Holds the CPUs' wake-up latency limit (PM QoS, /dev/cpu_dma_latency) at
// 0 us while it lives, as cyclictest does: otherwise an idle CPU may halt
// (the haltpoll and intel_idle states) and every wake-up of the RT loop pays
// the exit latency. Without access to the device it adds a note and holds
// nothing. Configuration time; release with the object.
class CpuWakeLatencyRequest {
 public:
  CpuWakeLatencyRequest() = default;
  CpuWakeLatencyRequest(const CpuWakeLatencyRequest&) = delete;
  CpuWakeLatencyRequest& operator=(const CpuWakeLatencyRequest&) = delete;
  ~CpuWakeLatencyRequest();

  bool acquire(RtSetupReport& report);
  bool held() const noexcept { return fd_ >= 0; }

 private:
  int fd_ = -1;
};

// A thread started with its ThreadSpec applied (stack size, policy, priority,
// CPU). If the scheduling attributes are refused (no CAP_SYS_NICE, no such
// CPU) and best_effort is set, the thread is started with default attributes
// and the refusal goes into the report; without best_effort nothing starts.
// A SCHED_FIFO spec also gets a 1 ns timer slack: the kernel ignores slack
// for real-time threads, but a best-effort fallback to SCHED_OTHER would
// otherwise wake up to 50 us late by default.
class SpecifiedThread {
 public:
  SpecifiedThread() = default;
  SpecifiedThread(const SpecifiedThread&) = delete;
  SpecifiedThread& operator=(const SpecifiedThread&) = delete;
  ~SpecifiedThread();

  // Configuration time. Returns whether the thread runs.
  bool start(const ThreadSpec& spec, bool best_effort, std::function<void()> body,
             RtSetupReport& report);
  void join();
  bool running() const noexcept { return started_; }

 private:
  static void* trampoline(void* self) noexcept;

  pthread_t thread_{};
  bool started_ = false;
  std::size_t prefault_bytes_ = 0;
  bool tight_timer_slack_ = false;
  std::function<void()> body_;
};

}  // namespace firmware
