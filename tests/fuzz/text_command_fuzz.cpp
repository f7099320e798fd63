// Fuzzes the text command input (bytes from a pipe, pty or FIFO): any byte
// stream, written to a pipe and read by TextCommandInput until the end of
// the stream. Checks its counters against a reference split of the same
// bytes into lines (written here, not shared with the input's code):
// every line is a command, unknown or overlong; the commands come out in
// order, those the full queue dropped counted; nothing else comes out.
#include <fcntl.h>
#include <unistd.h>

#include <array>
#include <cstdlib>
#include <string_view>
#include <vector>

#include "drivers/linux/posix_clock.hpp"
#include "drivers/linux/text_command_input.hpp"
#include "fuzz_entry_points.hpp"
#include "fuzz_support.hpp"

namespace hand_fuzz {
namespace {

struct Expected {
  std::vector<hal::UserCommand> commands;
  std::uint64_t unknown = 0;
  std::uint64_t overlong = 0;
};

Expected split_lines(std::string_view stream) {
  Expected expected;
  const auto take = [&](std::string_view line) {
    if (line.size() > drivers::TextCommandInput::kMaxLineLength) {
      ++expected.overlong;
      return;
    }
    if (line.empty()) {
      return;
    }
    // Blanks around a word; the five words of text_command_input.hpp.
    std::size_t first = 0;
    std::size_t last = line.size();
    const auto blank = [](char c) { return c == ' ' || c == '\t' || c == '\r'; };
    while (first < last && blank(line[first])) {
      ++first;
    }
    while (last > first && blank(line[last - 1])) {
      --last;
    }
    const std::string_view word = line.substr(first, last - first);
    constexpr std::array<std::pair<std::string_view, hal::UserCommand>, 5> kWords = {{
        {"close", hal::UserCommand::close},
        {"open", hal::UserCommand::open},
        {"stop", hal::UserCommand::stop},
        {"clear_fault", hal::UserCommand::clear_fault},
        {"shutdown", hal::UserCommand::shutdown},
    }};
    for (const auto& [text, command] : kWords) {
      if (word == text) {
        expected.commands.push_back(command);
        return;
      }
    }
    ++expected.unknown;
  };
  std::size_t start = 0;
  for (std::size_t i = 0; i < stream.size(); ++i) {
    if (stream[i] == '\n') {
      take(stream.substr(start, i - start));
      start = i + 1;
    }
  }
  take(stream.substr(start));  // the last line, without its newline
  return expected;
}

}  // namespace

int text_command_one_input(const std::uint8_t* data, std::size_t size) {
  // A pipe holds 64 KiB; the input is written whole before it is read.
  if (size > kMaxPipedInput) {
    return 0;
  }
  const int read_fd = pipe_holding(data, size);
  const drivers::PosixClock clock;
  drivers::TextCommandInput input(clock, read_fd);
  std::vector<hal::UserCommand> received;
  hal::Status status = hal::Status::ok;
  // Each poll reads at most 1 KiB: bounded, whatever the input.
  for (std::size_t polls = 0; polls < size + 16 && status != hal::Status::closed; ++polls) {
    hal::CommandEvent event{};
    status = input.poll(event);
    check(status == hal::Status::ok || status == hal::Status::would_block ||
          status == hal::Status::closed);
    if (status == hal::Status::ok) {
      received.push_back(event.command);
    }
  }
  ::close(read_fd);
  check(status == hal::Status::closed);
  const Expected expected =
      split_lines(std::string_view(reinterpret_cast<const char*>(data), size));
  const drivers::TextInputCounters& counters = input.counters();
  check(counters.end_of_stream);
  check(counters.commands == expected.commands.size());
  check(counters.unknown_lines == expected.unknown);
  check(counters.overlong_lines == expected.overlong);
  check(received.size() + counters.dropped_commands == counters.commands);
  // What came out is the commands in order, less the dropped ones.
  check_in_order_subset(received, expected.commands);
  return 0;
}

}  // namespace hand_fuzz

#ifndef HAND_FUZZ_NO_ENTRY_POINT
extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return hand_fuzz::text_command_one_input(data, size);
}
#endif
