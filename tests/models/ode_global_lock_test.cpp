// The process-wide ODE lock: an ordinary lock between threads, and with
// priority inheritance, so a SCHED_FIFO waiter lifts a preempted holder;
// misuse of the lock aborts.
#include <gtest/gtest.h>
#include <pthread.h>
#include <sched.h>
#include <sys/syscall.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <fstream>
#include <mutex>
#include <sstream>
#include <string>
#include <thread>

#include "planner/models/ode_thread.hpp"

namespace planner::models {
namespace {

// Field 18 of /proc/self/task/TID/stat: the kernel's effective priority
// (20 for a nice-0 SCHED_OTHER task, -1 - rt_priority for SCHED_FIFO),
// which includes a priority-inheritance boost.
int effective_priority(pid_t tid) {
  std::ifstream stat("/proc/self/task/" + std::to_string(tid) + "/stat");
  std::string text;
  std::getline(stat, text);
  // The command name (field 2) may hold spaces: count fields after its ')'.
  std::istringstream fields(text.substr(text.rfind(')') + 2));
  std::string field;
  for (int index = 3; index <= 18 && fields >> field; ++index) {
  }
  return std::stoi(field);
}

TEST(OdeGlobalLock, ExcludesOtherThreadsUntilUnlocked) {
  PriorityInheritanceMutex& mutex = ode_global_mutex();
  std::unique_lock<PriorityInheritanceMutex> held(mutex);
  bool taken_while_held = true;
  std::thread([&] { taken_while_held = mutex.try_lock(); }).join();
  EXPECT_FALSE(taken_while_held);
  held.unlock();
  bool taken_after = false;
  std::thread([&] {
    taken_after = mutex.try_lock();
    if (taken_after) {
      mutex.unlock();
    }
  }).join();
  EXPECT_TRUE(taken_after);
}

TEST(OdeGlobalLock, FifoWaiterLendsItsPriorityToTheHolder) {
  if (!ode_global_mutex().inherits_priority()) {
    GTEST_SKIP() << "no priority-inheritance futexes here (glibc refused PTHREAD_PRIO_INHERIT; "
                    "qemu-user, for one, may lack them), so the lock is a plain mutex";
  }
  constexpr int kWaiterPriority = 10;
  std::atomic<pid_t> holder_tid{0};
  std::atomic<bool> release{false};
  std::atomic<bool> holding{false};
  std::thread holder([&] {
    holder_tid = static_cast<pid_t>(::syscall(SYS_gettid));
    const std::lock_guard<PriorityInheritanceMutex> lock(ode_global_mutex());
    holding = true;
    while (!release) {
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
    }
  });
  while (!holding) {
    std::this_thread::yield();
  }
  const int before = effective_priority(holder_tid);

  std::atomic<int> waiter_setup{-1};
  std::thread waiter([&] {
    sched_param parameters{};
    parameters.sched_priority = kWaiterPriority;
    waiter_setup = pthread_setschedparam(pthread_self(), SCHED_FIFO, &parameters);
    if (waiter_setup == 0) {
      const std::lock_guard<PriorityInheritanceMutex> lock(ode_global_mutex());
    }
  });
  while (waiter_setup == -1) {
    std::this_thread::yield();
  }
  int during = before;
  if (waiter_setup == 0) {
    // The waiter blocks on the lock at once; give the kernel a moment.
    for (int attempt = 0; attempt < 200 && during == before; ++attempt) {
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
      during = effective_priority(holder_tid);
    }
  }
  release = true;
  holder.join();
  waiter.join();
  if (waiter_setup != 0) {
    GTEST_SKIP() << "SCHED_FIFO not permitted here (pthread_setschedparam: " << waiter_setup
                 << "), so priority inheritance cannot be observed";
  }
  EXPECT_EQ(before, 20) << "the holder starts as a nice-0 SCHED_OTHER thread";
  EXPECT_EQ(during, -1 - kWaiterPriority) << "boosted to the FIFO waiter's priority";
}

// glibc checks the owner of a priority-inheritance mutex on unlock (EPERM);
// the wrapper must not carry on as if the unlock had worked.
TEST(PriorityInheritanceMutexDeathTest, UnlockWithoutHoldingItAborts) {
  PriorityInheritanceMutex mutex;
  if (!mutex.inherits_priority()) {
    GTEST_SKIP() << "a plain mutex does not check its owner on unlock";
  }
  EXPECT_DEATH(mutex.unlock(), "PriorityInheritanceMutex: unlock failed");
}

}  // namespace
}  // namespace planner::models
