// Linux real-time set-up: mlockall, pthread attributes, stack pre-faulting.
#include "firmware/realtime_setup.hpp"

#include <alloca.h>
#include <fcntl.h>
#include <sched.h>
#include <sys/mman.h>
#include <sys/prctl.h>
#include <unistd.h>

#include <cerrno>
#include <cstdint>
#include <cstring>
#include <string>
#include <utility>

#include "hal/errno_text.hpp"

namespace firmware {

namespace {

// Leaves room below the pre-faulted region for the frames of the trampoline
// and of functions called later, so pre-faulting never overflows the stack.
constexpr std::size_t kStackHeadroomBytes = 32 * 1024;

}  // namespace

void lock_process_memory(RtSetupReport& report) {
  if (mlockall(MCL_CURRENT | MCL_FUTURE) != 0) {
    const int error_number = errno;
    report.failures.push_back(
        "mlockall(MCL_CURRENT|MCL_FUTURE) failed: " + hal::errno_text(error_number) +
        " (needs CAP_IPC_LOCK or a memlock limit; see ulimit -l)");
  }
}

// noinline: the alloca'd region must be released when this returns, not
// when an inlining caller does.
__attribute__((noinline)) void prefault_stack(std::size_t bytes) noexcept {
  constexpr std::size_t kPageBytes = 4096;
  auto* region = static_cast<volatile unsigned char*>(alloca(bytes));
  for (std::size_t offset = 0; offset < bytes; offset += kPageBytes) {
    region[offset] = 0;
  }
}

CpuWakeLatencyRequest::~CpuWakeLatencyRequest() {
  if (fd_ >= 0) {
    ::close(fd_);  // the kernel drops the request with the last descriptor
  }
}

bool CpuWakeLatencyRequest::acquire(RtSetupReport& report) {
  if (fd_ >= 0) {
    return true;
  }
  constexpr const char* kDevice = "/dev/cpu_dma_latency";
  const int fd = ::open(kDevice, O_WRONLY | O_CLOEXEC);
  if (fd < 0) {
    const int error_number = errno;
    report.notes.push_back(std::string("no CPU wake-up latency request: open ") + kDevice + ": " +
                           hal::errno_text(error_number) +
                           " (idle CPUs may halt; wake-ups pay the exit latency)");
    return false;
  }
  const std::int32_t latency_us = 0;
  if (::write(fd, &latency_us, sizeof(latency_us)) != static_cast<ssize_t>(sizeof(latency_us))) {
    const int error_number = errno;
    ::close(fd);
    report.notes.push_back(std::string("no CPU wake-up latency request: write ") + kDevice + ": " +
                           hal::errno_text(error_number));
    return false;
  }
  fd_ = fd;
  return true;
}

SpecifiedThread::~SpecifiedThread() {
  join();
}

void* SpecifiedThread::trampoline(void* self) noexcept {
  auto* thread = static_cast<SpecifiedThread*>(self);
  if (thread->tight_timer_slack_) {
    prctl(PR_SET_TIMERSLACK, 1UL, 0UL, 0UL, 0UL);  // 0 would mean "the default" again
  }
  prefault_stack(thread->prefault_bytes_);
  thread->body_();
  return nullptr;
}

bool SpecifiedThread::start(const ThreadSpec& spec, bool best_effort, std::function<void()> body,
                            RtSetupReport& report) {
  body_ = std::move(body);
  tight_timer_slack_ = spec.policy == SchedulingPolicy::fifo;
  prefault_bytes_ = spec.stack_bytes > 2 * kStackHeadroomBytes
                        ? spec.stack_bytes - kStackHeadroomBytes
                        : spec.stack_bytes / 2;
  const std::string name(spec.name);

  pthread_attr_t attributes;
  pthread_attr_init(&attributes);
  if (spec.stack_bytes > 0) {
    pthread_attr_setstacksize(&attributes, spec.stack_bytes);
  }
  if (spec.policy == SchedulingPolicy::fifo) {
    sched_param parameters{};
    parameters.sched_priority = spec.priority;
    pthread_attr_setinheritsched(&attributes, PTHREAD_EXPLICIT_SCHED);
    pthread_attr_setschedpolicy(&attributes, SCHED_FIFO);
    pthread_attr_setschedparam(&attributes, &parameters);
  }
  if (spec.cpu >= 0) {
    cpu_set_t cpus;
    CPU_ZERO(&cpus);
    CPU_SET(static_cast<std::size_t>(spec.cpu), &cpus);
    pthread_attr_setaffinity_np(&attributes, sizeof(cpus), &cpus);
  }
  int result = pthread_create(&thread_, &attributes, &SpecifiedThread::trampoline, this);
  pthread_attr_destroy(&attributes);

  if (result != 0) {
    const std::string wanted = (spec.policy == SchedulingPolicy::fifo
                                    ? "SCHED_FIFO priority " + std::to_string(spec.priority)
                                    : std::string("SCHED_OTHER")) +
                               (spec.cpu >= 0 ? " on CPU " + std::to_string(spec.cpu) : "");
    report.failures.push_back("thread " + name + ": cannot start with " + wanted + ": " +
                              hal::errno_text(result) +
                              " (needs CAP_SYS_NICE or an rtprio limit, and the CPU must exist)");
    if (!best_effort) {
      return false;
    }
    pthread_attr_init(&attributes);
    if (spec.stack_bytes > 0) {
      pthread_attr_setstacksize(&attributes, spec.stack_bytes);
    }
    result = pthread_create(&thread_, &attributes, &SpecifiedThread::trampoline, this);
    pthread_attr_destroy(&attributes);
    if (result != 0) {
      report.failures.push_back("thread " + name + ": cannot start even with default attributes: " +
                                hal::errno_text(result));
      return false;
    }
  }
  started_ = true;
  pthread_setname_np(thread_, name.substr(0, 15).c_str());
  return true;
}

void SpecifiedThread::join() {
  if (started_) {
    pthread_join(thread_, nullptr);
    started_ = false;
  }
}

}  // namespace firmware
