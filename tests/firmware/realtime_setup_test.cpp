// Real-time set-up: threads start with their spec or, in best-effort mode,
// without it, and every refusal is reported with its reason.
#include "firmware/realtime_setup.hpp"

#include <fcntl.h>
#include <gtest/gtest.h>
#include <sched.h>
#include <sys/mman.h>
#include <sys/prctl.h>
#include <unistd.h>

#include <atomic>
#include <cstdint>

namespace {

// No machine has CPU 1023 online: affinity to it is refused deterministically.
constexpr firmware::ThreadSpec kImpossibleSpec{"test-impossible", firmware::SchedulingPolicy::other,
                                               0, 1023, 128 * 1024};

TEST(RealtimeSetup, RefusedAttributesStopTheThreadWithoutBestEffort) {
  firmware::RtSetupReport report;
  firmware::SpecifiedThread thread;
  std::atomic<bool> ran{false};
  EXPECT_FALSE(thread.start(
      kImpossibleSpec, false, [&] { ran = true; }, report));
  EXPECT_FALSE(thread.running());
  ASSERT_EQ(report.failures.size(), 1U);
  EXPECT_NE(report.failures[0].find("thread test-impossible"), std::string::npos);
  EXPECT_NE(report.failures[0].find("on CPU 1023"), std::string::npos);
  EXPECT_FALSE(ran.load());
}

TEST(RealtimeSetup, BestEffortStartsTheThreadAnywayAndReportsWhy) {
  firmware::RtSetupReport report;
  firmware::SpecifiedThread thread;
  std::atomic<bool> ran{false};
  EXPECT_TRUE(thread.start(
      kImpossibleSpec, true, [&] { ran = true; }, report));
  thread.join();
  EXPECT_TRUE(ran.load());
  EXPECT_FALSE(report.ok());
}

TEST(RealtimeSetup, AnOrdinarySpecStartsCleanly) {
  constexpr firmware::ThreadSpec spec{"test-plain", firmware::SchedulingPolicy::other, 0, -1,
                                      256 * 1024};
  firmware::RtSetupReport report;
  firmware::SpecifiedThread thread;
  std::atomic<int> cpu{-2};
  ASSERT_TRUE(thread.start(
      spec, false, [&] { cpu = sched_getcpu(); }, report));
  thread.join();
  EXPECT_TRUE(report.ok());
  EXPECT_GE(cpu.load(), 0);
}

TEST(RealtimeSetup, PinnedThreadRunsOnItsCpu) {
  constexpr firmware::ThreadSpec spec{"test-pinned", firmware::SchedulingPolicy::other, 0, 0,
                                      256 * 1024};
  firmware::RtSetupReport report;
  firmware::SpecifiedThread thread;
  std::atomic<int> cpu{-2};
  ASSERT_TRUE(thread.start(
      spec, false, [&] { cpu = sched_getcpu(); }, report));
  thread.join();
  EXPECT_EQ(cpu.load(), 0);
}

TEST(RealtimeSetup, FifoThreadEitherRunsAtItsPriorityOrIsReported) {
  constexpr firmware::ThreadSpec spec{"test-fifo", firmware::SchedulingPolicy::fifo, 10, -1,
                                      256 * 1024};
  firmware::RtSetupReport report;
  firmware::SpecifiedThread thread;
  std::atomic<int> policy{-1};
  ASSERT_TRUE(thread.start(
      spec, true, [&] { policy = sched_getscheduler(0); }, report));
  thread.join();
  if (report.ok()) {
    EXPECT_EQ(policy.load(), SCHED_FIFO);
  } else {
    // No CAP_SYS_NICE here: the refusal names the thread and the policy.
    EXPECT_NE(report.failures[0].find("SCHED_FIFO priority 10"), std::string::npos);
    EXPECT_EQ(policy.load(), SCHED_OTHER);
  }
}

TEST(RealtimeSetup, LockingMemoryEitherSucceedsOrSaysWhy) {
  firmware::RtSetupReport report;
  firmware::lock_process_memory(report);
  if (!report.ok()) {
    EXPECT_NE(report.failures[0].find("mlockall"), std::string::npos);
  }
  munlockall();
}

TEST(RealtimeSetup, PrefaultingTheStackIsSafe) {
  firmware::prefault_stack(128 * 1024);
  SUCCEED();
}

TEST(RealtimeSetup, FifoSpecWakesWithATightTimerSlack) {
  // Under SCHED_FIFO the kernel keeps the slack at 0 (6.7+ ignores the
  // request); when best effort ran the thread as SCHED_OTHER, where the slack
  // decides how late a wake-up may be, the request makes it 1 ns.
  constexpr firmware::ThreadSpec spec{"test-slack", firmware::SchedulingPolicy::fifo, 10, -1,
                                      256 * 1024};
  firmware::RtSetupReport report;
  firmware::SpecifiedThread thread;
  std::atomic<long> slack_ns{-1};
  std::atomic<int> policy{-1};
  ASSERT_TRUE(thread.start(
      spec, true,
      [&] {
        slack_ns = prctl(PR_GET_TIMERSLACK, 0, 0, 0, 0);
        policy = sched_getscheduler(0);
      },
      report));
  thread.join();
  if (policy.load() == SCHED_FIFO) {
    EXPECT_LE(slack_ns.load(), 1);
  } else {
    EXPECT_EQ(slack_ns.load(), 1);
  }
}

TEST(RealtimeSetup, WakeLatencyRequestIsHeldOrNoted) {
  firmware::RtSetupReport report;
  firmware::CpuWakeLatencyRequest request;
  if (!request.acquire(report)) {
    ASSERT_EQ(report.notes.size(), 1U);
    EXPECT_NE(report.notes[0].find("/dev/cpu_dma_latency"), std::string::npos) << report.notes[0];
    EXPECT_TRUE(report.ok()) << "an optional step never fails the set-up";
    GTEST_SKIP() << "no access to /dev/cpu_dma_latency here: " << report.notes[0];
  }
  // Reading the device gives the system-wide limit now in force.
  const int fd = ::open("/dev/cpu_dma_latency", O_RDONLY | O_CLOEXEC);
  ASSERT_GE(fd, 0);
  std::int32_t limit_us = -1;
  EXPECT_EQ(::read(fd, &limit_us, sizeof(limit_us)), static_cast<ssize_t>(sizeof(limit_us)));
  ::close(fd);
  EXPECT_EQ(limit_us, 0);
  EXPECT_TRUE(report.notes.empty());
}

}  // namespace
