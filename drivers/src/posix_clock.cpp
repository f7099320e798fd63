#include "drivers/linux/posix_clock.hpp"

#include <cerrno>
#include <ctime>

namespace drivers {

hal::TimeNs PosixClock::now_ns() const noexcept {
  timespec now{};
  clock_gettime(CLOCK_MONOTONIC, &now);
  return static_cast<hal::TimeNs>(now.tv_sec) * hal::kNanosecondsPerSecond + now.tv_nsec;
}

hal::Status PosixClock::sleep_until_ns(hal::TimeNs deadline_ns) noexcept {
  timespec deadline{};
  deadline.tv_sec = static_cast<time_t>(deadline_ns / hal::kNanosecondsPerSecond);
  deadline.tv_nsec = static_cast<long>(deadline_ns % hal::kNanosecondsPerSecond);
  // A signal interrupts the sleep; resume it, the deadline is absolute.
  int result = 0;
  do {
    result = clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &deadline, nullptr);
  } while (result == EINTR);
  return result == 0 ? hal::Status::ok : hal::Status::io_error;
}

}  // namespace drivers
