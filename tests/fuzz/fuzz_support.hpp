// What the fuzz bodies share: a property check that aborts (libFuzzer and
// the gcc entry-point test both see a crash) naming the file and line that
// failed, and a pipe holding an input, for the backends that read a file
// descriptor.
#pragma once

#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <vector>

namespace hand_fuzz {

inline void check(bool condition, const char* file = __builtin_FILE(),
                  int line = __builtin_LINE()) {
  if (!condition) {
    std::fprintf(stderr, "%s:%d: fuzz property failed\n", file, line);
    std::abort();
  }
}

// A pipe holding data, its write end closed: the read end, which the caller
// owns. A pipe buffers 64 KiB, so data must be smaller (callers skip larger
// inputs).
inline constexpr std::size_t kMaxPipedInput = 60000;
inline int pipe_holding(const std::uint8_t* data, std::size_t size) {
  check(size <= kMaxPipedInput);
  int fds[2] = {-1, -1};
  check(::pipe(fds) == 0);
  std::size_t written = 0;
  while (written < size) {
    const ssize_t n = ::write(fds[1], data + written, size - written);
    check(n > 0);
    written += static_cast<std::size_t>(n);
  }
  ::close(fds[1]);
  return fds[0];
}

// `received` is `expected` in order with some left out (what a full queue
// dropped), nothing added.
template <typename T>
void check_in_order_subset(const std::vector<T>& received, const std::vector<T>& expected) {
  std::size_t next = 0;
  for (const T& item : received) {
    while (next < expected.size() && expected[next] != item) {
      ++next;
    }
    check(next < expected.size());
    ++next;
  }
}

}  // namespace hand_fuzz
