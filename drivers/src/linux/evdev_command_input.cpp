// evdev backend: reads struct input_event records, EV_KEY presses only.
#include "drivers/linux/evdev_command_input.hpp"

#include <fcntl.h>
#include <linux/input.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "hal/errno_text.hpp"

namespace drivers {

static_assert(sizeof(input_event) <= 24, "partial buffer must hold one input_event");

bool KeyMap::add(std::uint16_t key_code, hal::UserCommand command) noexcept {
  if (count == kMaxBindings) {
    return false;
  }
  bindings[count++] = KeyBinding{key_code, command};
  return true;
}

const KeyBinding* KeyMap::find(std::uint16_t key_code) const noexcept {
  for (std::size_t i = 0; i < count; ++i) {
    if (bindings[i].key_code == key_code) {
      return &bindings[i];
    }
  }
  return nullptr;
}

KeyMap default_key_map() noexcept {
  KeyMap map;
  map.add(KEY_SPACE, hal::UserCommand::close);
  map.add(BTN_LEFT, hal::UserCommand::close);
  map.add(KEY_ENTER, hal::UserCommand::open);
  map.add(BTN_RIGHT, hal::UserCommand::open);
  map.add(KEY_ESC, hal::UserCommand::stop);
  return map;
}

EvdevCommandInput::EvdevCommandInput(const hal::Clock& clock, const KeyMap& key_map) noexcept
    : clock_(clock), key_map_(key_map) {}

EvdevCommandInput::~EvdevCommandInput() {
  if (fd_ >= 0) {
    ::close(fd_);
  }
}

hal::Status EvdevCommandInput::open(std::string_view device_path, std::string& error) {
  const std::string path(device_path);
  const int fd = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC);
  if (fd < 0) {
    error = "cannot open input device '" + path + "': " + hal::errno_text(errno);
    return hal::Status::io_error;
  }
  adopt_fd(fd);
  return hal::Status::ok;
}

void EvdevCommandInput::adopt_fd(int fd) noexcept {
  if (fd_ >= 0) {
    ::close(fd_);
  }
  fd_ = fd;
  const int flags = ::fcntl(fd_, F_GETFL);
  if (flags >= 0) {
    (void)::fcntl(fd_, F_SETFL, flags | O_NONBLOCK);
  }
  partial_size_ = 0;
}

hal::Status EvdevCommandInput::poll(hal::CommandEvent& event) noexcept {
  if (queue_.pop(event)) {
    return hal::Status::ok;
  }
  if (fd_ < 0) {
    return hal::Status::closed;
  }
  constexpr std::size_t kEventSize = sizeof(input_event);
  // Bounded: at most a handful of reads per poll.
  for (int reads = 0; reads < 8; ++reads) {
    const ssize_t got = ::read(fd_, partial_.data() + partial_size_, kEventSize - partial_size_);
    if (got < 0) {
      if (errno == EINTR) {
        continue;
      }
      if (errno == EAGAIN || errno == EWOULDBLOCK) {
        break;
      }
      return errno == ENODEV ? hal::Status::closed : hal::Status::io_error;
    }
    if (got == 0) {
      break;  // a pipe at end of stream; a real device never returns 0
    }
    partial_size_ += static_cast<std::size_t>(got);
    if (partial_size_ < kEventSize) {
      ++counters_.short_reads;
      continue;
    }
    partial_size_ = 0;
    input_event input{};
    std::memcpy(&input, partial_.data(), kEventSize);
    if (input.type != EV_KEY || input.value != 1) {
      continue;  // releases, autorepeat and sync reports
    }
    ++counters_.key_presses;
    const KeyBinding* binding = key_map_.find(input.code);
    if (binding == nullptr) {
      ++counters_.unmapped_keys;
      continue;
    }
    (void)queue_.push(hal::CommandEvent{binding->command, clock_.now_ns()});
  }
  return queue_.pop(event) ? hal::Status::ok : hal::Status::would_block;
}

EvdevCounters EvdevCommandInput::counters() const noexcept {
  EvdevCounters counters = counters_;
  counters.dropped_commands = queue_.dropped();
  return counters;
}

}  // namespace drivers
