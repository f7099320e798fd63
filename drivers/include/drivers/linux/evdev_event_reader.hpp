// The record layer the evdev backends share (EvdevCommandInput,
// EvdevPostureChannel): struct input_event records from a non-blocking
// descriptor, a record split across reads kept until it is whole.
#pragma once

#include <linux/input.h>

#include <array>
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

#include "hal/status.hpp"

namespace drivers {

class EvdevEventReader {
 public:
  EvdevEventReader() = default;
  ~EvdevEventReader();
  EvdevEventReader(const EvdevEventReader&) = delete;
  EvdevEventReader& operator=(const EvdevEventReader&) = delete;

  // Opens the device read-only, non-blocking; the error names the path.
  hal::Status open(std::string_view device_path, std::string& error);
  // Takes over an open descriptor (made non-blocking; tests use a pipe).
  void adopt_fd(int fd) noexcept;
  void close() noexcept;
  int fd() const noexcept { return fd_; }

  // The next whole record: ok; would_block when none is waiting; closed
  // when the device went away (ENODEV, or a pipe's end); io_error otherwise.
  // \note real-time safe
  hal::Status next(input_event& event) noexcept;

  // Reads that ended inside a record (the rest came later, or never).
  std::uint64_t short_reads() const noexcept { return short_reads_; }

 private:
  int fd_ = -1;
  std::array<std::uint8_t, 24> partial_{};  // sizeof(input_event) on 64-bit
  std::size_t partial_size_ = 0;
  std::uint64_t short_reads_ = 0;
};

}  // namespace drivers
