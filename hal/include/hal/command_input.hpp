// The user's commands: the paper's single "close all fingers", its "open",
// and room for more (stop, fault clear) from any button, pedal or keyboard.
#pragma once

#include <cstdint>
#include <string_view>

#include "hal/clock.hpp"
#include "hal/status.hpp"

namespace hal {

enum class UserCommand : std::uint8_t { close, open, stop, clear_fault, shutdown };

constexpr std::string_view to_string(UserCommand command) noexcept {
  switch (command) {
    case UserCommand::close:
      return "close";
    case UserCommand::open:
      return "open";
    case UserCommand::stop:
      return "stop";
    case UserCommand::clear_fault:
      return "clear_fault";
    case UserCommand::shutdown:
      return "shutdown";
  }
  return "unknown";
}

struct CommandEvent {
  UserCommand command = UserCommand::stop;
  TimeNs time_ns = 0;
};

class CommandInput {
 public:
  virtual ~CommandInput() = default;

  // Takes the oldest pending command, or returns would_block at once.
  // \note real-time safe
  virtual Status poll(CommandEvent& event) noexcept = 0;
};

}  // namespace hal
