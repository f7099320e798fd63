// hal::CommandInput from a line-oriented text stream (stdin, a FIFO, a pty)
// for bench use: "close", "open", "stop", "clear_fault", "shutdown", one per
// line. Unknown and overlong lines are counted and skipped.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string_view>

#include "drivers/linux/command_queue.hpp"
#include "hal/clock.hpp"
#include "hal/command_input.hpp"

namespace drivers {

struct TextInputCounters {
  std::uint64_t commands = 0;
  std::uint64_t unknown_lines = 0;
  std::uint64_t overlong_lines = 0;
  std::uint64_t dropped_commands = 0;
  bool end_of_stream = false;
};

// "close", " open\r", ... -> the command; surrounding blanks ignored.
std::optional<hal::UserCommand> parse_command_line(std::string_view line) noexcept;

class TextCommandInput final : public hal::CommandInput {
 public:
  static constexpr std::size_t kMaxLineLength = 64;

  // fd is made non-blocking; it is not closed by this object.
  TextCommandInput(const hal::Clock& clock, int fd) noexcept;

  hal::Status poll(hal::CommandEvent& event) noexcept override;
  const TextInputCounters& counters() const noexcept;

 private:
  void take_line() noexcept;

  const hal::Clock& clock_;
  int fd_;
  CommandQueue queue_;
  std::array<char, kMaxLineLength> line_{};
  std::size_t line_size_ = 0;
  bool line_overlong_ = false;
  mutable TextInputCounters counters_{};
};

}  // namespace drivers
