// The evdev record layer; see the header.
#include "drivers/linux/evdev_event_reader.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "hal/errno_text.hpp"

namespace drivers {

static_assert(sizeof(input_event) <= 24, "partial buffer must hold one input_event");

EvdevEventReader::~EvdevEventReader() {
  close();
}

void EvdevEventReader::close() noexcept {
  if (fd_ >= 0) {
    ::close(fd_);
    fd_ = -1;
  }
  partial_size_ = 0;
}

hal::Status EvdevEventReader::open(std::string_view device_path, std::string& error) {
  const std::string path(device_path);
  const int fd = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC);
  if (fd < 0) {
    error = "cannot open input device '" + path + "': " + hal::errno_text(errno);
    return hal::Status::io_error;
  }
  adopt_fd(fd);
  return hal::Status::ok;
}

void EvdevEventReader::adopt_fd(int fd) noexcept {
  close();
  fd_ = fd;
  const int flags = ::fcntl(fd_, F_GETFL);
  if (flags >= 0) {
    (void)::fcntl(fd_, F_SETFL, flags | O_NONBLOCK);
  }
  partial_size_ = 0;
}

hal::Status EvdevEventReader::next(input_event& event) noexcept {
  if (fd_ < 0) {
    return hal::Status::closed;
  }
  constexpr std::size_t kEventSize = sizeof(input_event);
  while (true) {
    const ssize_t got = ::read(fd_, partial_.data() + partial_size_, kEventSize - partial_size_);
    if (got < 0) {
      if (errno == EINTR) {
        continue;
      }
      if (errno == EAGAIN || errno == EWOULDBLOCK) {
        return hal::Status::would_block;
      }
      return errno == ENODEV ? hal::Status::closed : hal::Status::io_error;
    }
    if (got == 0) {
      return hal::Status::closed;  // a pipe at end of stream; a real device never returns 0
    }
    partial_size_ += static_cast<std::size_t>(got);
    if (partial_size_ < kEventSize) {
      ++short_reads_;
      continue;  // the rest may be there already; if not, the next read says so
    }
    partial_size_ = 0;
    std::memcpy(&event, partial_.data(), kEventSize);
    return hal::Status::ok;
  }
}

}  // namespace drivers
