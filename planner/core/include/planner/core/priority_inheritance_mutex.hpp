// A mutex with priority inheritance (PTHREAD_PRIO_INHERIT): a SCHED_FIFO
// thread that waits on it lends its priority to the holder, so a low-priority
// planner thread preempted while holding the lock cannot stall it for as long
// as other work keeps that holder off the CPU (priority inversion). std::mutex
// offers no protocol attribute, hence this small wrapper; it meets
// BasicLockable and Lockable, so std::lock_guard and std::unique_lock work.
#pragma once

#include <pthread.h>

#include <cstdio>
#include <cstdlib>

namespace planner {

class PriorityInheritanceMutex {
 public:
  PriorityInheritanceMutex() noexcept {
    pthread_mutexattr_t attributes;
    pthread_mutexattr_init(&attributes);
    pthread_mutexattr_setprotocol(&attributes, PTHREAD_PRIO_INHERIT);
    inherits_priority_ = pthread_mutex_init(&mutex_, &attributes) == 0;
    pthread_mutexattr_destroy(&attributes);
    // glibc refuses PTHREAD_PRIO_INHERIT where the kernel (or an emulator
    // such as qemu-user) has no PI futexes: a plain mutex still excludes.
    if (!inherits_priority_ && pthread_mutex_init(&mutex_, nullptr) != 0) {
      std::abort();  // no memory for a mutex: the process cannot keep its locking promise
    }
  }
  ~PriorityInheritanceMutex() { pthread_mutex_destroy(&mutex_); }
  PriorityInheritanceMutex(const PriorityInheritanceMutex&) = delete;
  PriorityInheritanceMutex& operator=(const PriorityInheritanceMutex&) = delete;

  // pthread reports only misuse here (EINVAL, EPERM: a destroyed mutex, an
  // unlock by a thread that does not hold it). Carrying on would break the
  // exclusion callers rely on, and no noexcept caller could handle it, so a
  // failure aborts with a message.
  void lock() noexcept { check(pthread_mutex_lock(&mutex_), "lock"); }
  bool try_lock() noexcept { return pthread_mutex_trylock(&mutex_) == 0; }
  void unlock() noexcept { check(pthread_mutex_unlock(&mutex_), "unlock"); }

  // False where the system has no priority-inheritance futexes.
  bool inherits_priority() const noexcept { return inherits_priority_; }

 private:
  static void check(int error, const char* operation) noexcept {
    if (error != 0) {
      // The errno number, not its text: strerror is not thread-safe and the
      // text would allocate on the way to abort.
      std::fprintf(stderr, "PriorityInheritanceMutex: %s failed: errno %d\n", operation, error);
      std::abort();
    }
  }

  pthread_mutex_t mutex_{};
  bool inherits_priority_ = false;
};

}  // namespace planner
