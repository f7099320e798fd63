// The text of an errno value for error messages. std::strerror may share a
// static buffer between threads (POSIX; clang-tidy's concurrency-mt-unsafe);
// the standard library's generic_category() message does not.
#pragma once

#include <string>
#include <system_error>

namespace hal {

inline std::string errno_text(int error_number) {
  return std::generic_category().message(error_number);
}

}  // namespace hal
