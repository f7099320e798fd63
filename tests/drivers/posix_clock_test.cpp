#include "drivers/linux/posix_clock.hpp"

#include <gtest/gtest.h>

TEST(PosixClock, IsMonotonic) {
  drivers::PosixClock clock;
  const hal::TimeNs first = clock.now_ns();
  const hal::TimeNs second = clock.now_ns();
  EXPECT_LE(first, second);
}

TEST(PosixClock, SleepsUntilAnAbsoluteDeadline) {
  drivers::PosixClock clock;
  const hal::TimeNs deadline = clock.now_ns() + 2'000'000;
  ASSERT_EQ(clock.sleep_until_ns(deadline), hal::Status::ok);
  EXPECT_GE(clock.now_ns(), deadline);
}

TEST(PosixClock, ReturnsAtOnceForAPastDeadline) {
  drivers::PosixClock clock;
  const hal::TimeNs start = clock.now_ns();
  ASSERT_EQ(clock.sleep_until_ns(start - 1'000'000'000), hal::Status::ok);
  EXPECT_LT(clock.now_ns() - start, 100'000'000);
}
