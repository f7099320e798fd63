// hal::CommandInput from a Linux input device (evdev): any USB button, foot
// pedal or keyboard. Key presses map to commands through a configurable table.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <string_view>

#include "drivers/linux/command_queue.hpp"
#include "drivers/linux/evdev_event_reader.hpp"
#include "hal/clock.hpp"
#include "hal/command_input.hpp"

namespace drivers {

struct KeyBinding {
  std::uint16_t key_code = 0;  // linux/input-event-codes.h KEY_* / BTN_*
  hal::UserCommand command = hal::UserCommand::stop;
};

struct KeyMap {
  static constexpr std::size_t kMaxBindings = 16;
  std::array<KeyBinding, kMaxBindings> bindings{};
  std::size_t count = 0;

  bool add(std::uint16_t key_code, hal::UserCommand command) noexcept;
  const KeyBinding* find(std::uint16_t key_code) const noexcept;
};

// Space or left button: close; Enter or right button: open; Esc: stop.
KeyMap default_key_map() noexcept;

struct EvdevCounters {
  std::uint64_t key_presses = 0;
  std::uint64_t unmapped_keys = 0;
  std::uint64_t short_reads = 0;
  std::uint64_t dropped_commands = 0;
};

class EvdevCommandInput final : public hal::CommandInput {
 public:
  EvdevCommandInput(const hal::Clock& clock, const KeyMap& key_map) noexcept;
  EvdevCommandInput(const EvdevCommandInput&) = delete;
  EvdevCommandInput& operator=(const EvdevCommandInput&) = delete;

  hal::Status open(std::string_view device_path, std::string& error);
  // Takes over an already open descriptor (tests use a pipe).
  void adopt_fd(int fd) noexcept;

  // The oldest pending command; closed / io_error once the device is gone
  // and nothing is pending.
  hal::Status poll(hal::CommandEvent& event) noexcept override;
  EvdevCounters counters() const noexcept;

 private:
  const hal::Clock& clock_;
  KeyMap key_map_;
  EvdevEventReader reader_;
  CommandQueue queue_;
  EvdevCounters counters_{};
};

}  // namespace drivers
