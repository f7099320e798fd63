// Line-oriented text backend for bench use.
#include "drivers/linux/text_command_input.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>

namespace drivers {
namespace {

constexpr std::array<hal::UserCommand, 5> kCommands{
    hal::UserCommand::close, hal::UserCommand::open, hal::UserCommand::stop,
    hal::UserCommand::clear_fault, hal::UserCommand::shutdown};

bool is_blank(char c) noexcept {
  return c == ' ' || c == '\t' || c == '\r';
}

}  // namespace

std::optional<hal::UserCommand> parse_command_line(std::string_view line) noexcept {
  while (!line.empty() && is_blank(line.front())) {
    line.remove_prefix(1);
  }
  while (!line.empty() && is_blank(line.back())) {
    line.remove_suffix(1);
  }
  for (hal::UserCommand command : kCommands) {
    if (line == hal::to_string(command)) {
      return command;
    }
  }
  return std::nullopt;
}

TextCommandInput::TextCommandInput(const hal::Clock& clock, int fd) noexcept
    : clock_(clock), fd_(fd) {
  const int flags = ::fcntl(fd_, F_GETFL);
  if (flags >= 0) {
    (void)::fcntl(fd_, F_SETFL, flags | O_NONBLOCK);
  }
}

void TextCommandInput::take_line() noexcept {
  if (line_overlong_) {
    ++counters_.overlong_lines;
  } else if (line_size_ > 0) {
    const auto command = parse_command_line(std::string_view(line_.data(), line_size_));
    if (command) {
      ++counters_.commands;
      (void)queue_.push(hal::CommandEvent{*command, clock_.now_ns()});
    } else {
      ++counters_.unknown_lines;
    }
  }
  line_size_ = 0;
  line_overlong_ = false;
}

hal::Status TextCommandInput::poll(hal::CommandEvent& event) noexcept {
  if (queue_.pop(event)) {
    return hal::Status::ok;
  }
  std::array<char, 128> chunk{};
  for (int reads = 0; reads < 8 && !counters_.end_of_stream; ++reads) {
    const ssize_t got = ::read(fd_, chunk.data(), chunk.size());
    if (got < 0) {
      if (errno == EINTR) {
        continue;
      }
      if (errno == EAGAIN || errno == EWOULDBLOCK) {
        break;
      }
      return hal::Status::io_error;
    }
    if (got == 0) {
      counters_.end_of_stream = true;
      take_line();  // a last line without a newline still counts
      break;
    }
    for (ssize_t i = 0; i < got; ++i) {
      const char c = chunk[static_cast<std::size_t>(i)];
      if (c == '\n') {
        take_line();
      } else if (line_size_ < line_.size()) {
        line_[line_size_++] = c;
      } else {
        line_overlong_ = true;
      }
    }
  }
  if (queue_.pop(event)) {
    return hal::Status::ok;
  }
  return counters_.end_of_stream ? hal::Status::closed : hal::Status::would_block;
}

const TextInputCounters& TextCommandInput::counters() const noexcept {
  counters_.dropped_commands = queue_.dropped();
  return counters_;
}

}  // namespace drivers
