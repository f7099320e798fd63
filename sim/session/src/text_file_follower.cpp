// Non-blocking reads of a growing file; see the header.
#include "sim/text_file_follower.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <array>

namespace sim {

TextFileFollower::~TextFileFollower() {
  if (fd_ >= 0) {
    ::close(fd_);
  }
}

std::size_t TextFileFollower::poll(const std::function<void(std::string_view line)>& on_line) {
  if (fd_ < 0) {
    fd_ = ::open(path_.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC);
    if (fd_ < 0) {
      return 0;  // not written yet
    }
  }
  std::size_t lines = 0;
  std::array<char, 4096> buffer{};
  for (;;) {
    const ssize_t got = ::read(fd_, buffer.data(), buffer.size());
    if (got <= 0) {
      break;  // end of what is written so far (or an error: try again next poll)
    }
    partial_.append(buffer.data(), static_cast<std::size_t>(got));
  }
  std::size_t start = 0;
  for (std::size_t newline = partial_.find('\n'); newline != std::string::npos;
       newline = partial_.find('\n', start)) {
    on_line(std::string_view(partial_).substr(start, newline - start));
    ++lines;
    start = newline + 1;
  }
  partial_.erase(0, start);
  return lines;
}

}  // namespace sim
