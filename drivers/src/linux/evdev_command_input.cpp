// evdev backend: reads struct input_event records, EV_KEY presses only.
#include "drivers/linux/evdev_command_input.hpp"

#include <linux/input.h>

namespace drivers {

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

hal::Status EvdevCommandInput::open(std::string_view device_path, std::string& error) {
  return reader_.open(device_path, error);
}

void EvdevCommandInput::adopt_fd(int fd) noexcept {
  reader_.adopt_fd(fd);
}

hal::Status EvdevCommandInput::poll(hal::CommandEvent& event) noexcept {
  if (queue_.pop(event)) {
    return hal::Status::ok;
  }
  // Bounded: at most a handful of records per poll.
  hal::Status status = hal::Status::would_block;
  for (int records = 0; records < 8; ++records) {
    input_event input{};
    status = reader_.next(input);
    if (status != hal::Status::ok) {
      break;
    }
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
  if (queue_.pop(event)) {
    return hal::Status::ok;
  }
  return status == hal::Status::ok ? hal::Status::would_block : status;
}

EvdevCounters EvdevCommandInput::counters() const noexcept {
  EvdevCounters counters = counters_;
  counters.short_reads = reader_.short_reads();
  counters.dropped_commands = queue_.dropped();
  return counters;
}

}  // namespace drivers
