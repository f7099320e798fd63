// A pipe for feeding a driver bytes as its device would (the read end goes
// to the driver, the test writes the other).
#pragma once

#include <gtest/gtest.h>
#include <unistd.h>

#include <string_view>

namespace test_fakes {

struct Pipe {
  int read_end = -1;
  int write_end = -1;
  Pipe() {
    int fds[2];
    if (::pipe(fds) == 0) {
      read_end = fds[0];
      write_end = fds[1];
    }
  }
  ~Pipe() {
    close_write();
    if (read_end >= 0) {
      ::close(read_end);
    }
  }
  void write(std::string_view text) const {
    ASSERT_EQ(::write(write_end, text.data(), text.size()), static_cast<ssize_t>(text.size()));
  }
  void close_write() {
    if (write_end >= 0) {
      ::close(write_end);
      write_end = -1;
    }
  }
};

}  // namespace test_fakes
