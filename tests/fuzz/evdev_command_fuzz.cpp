// Fuzzes the evdev command input (input_event records from a button, pedal
// or keyboard): any byte stream, written to a pipe and read by
// EvdevCommandInput with the default key map. Checks its counters against a
// reference reading of the same records (written here): every key press
// counted, the mapped ones come out as commands in order (drops counted),
// releases, repeats and other event types ignored, and a trailing partial
// record counted as one short read and never acted on.
#include <fcntl.h>
#include <linux/input.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <vector>

#include "drivers/linux/evdev_command_input.hpp"
#include "drivers/linux/posix_clock.hpp"
#include "fuzz_entry_points.hpp"
#include "fuzz_support.hpp"

namespace hand_fuzz {
int evdev_command_one_input(const std::uint8_t* data, std::size_t size) {
  if (size > kMaxPipedInput) {  // a pipe holds 64 KiB; the input is written whole first
    return 0;
  }
  const int read_fd = pipe_holding(data, size);
  const drivers::PosixClock clock;
  const drivers::KeyMap key_map = drivers::default_key_map();
  drivers::EvdevCommandInput input(clock, key_map);
  input.adopt_fd(read_fd);  // closed by the input
  std::vector<hal::UserCommand> received;
  // Each poll reads at most 8 records: bounded, whatever the input.
  for (std::size_t polls = 0; polls < size / 8 + 16; ++polls) {
    hal::CommandEvent event{};
    const hal::Status status = input.poll(event);
    // closed: the pipe's writer is gone (all of the input written), as a
    // device unplugged.
    check(status == hal::Status::ok || status == hal::Status::would_block ||
          status == hal::Status::closed);
    if (status == hal::Status::ok) {
      received.push_back(event.command);
    }
  }
  // The reference: whole records, in order.
  std::vector<hal::UserCommand> expected;
  std::uint64_t presses = 0;
  std::uint64_t unmapped = 0;
  for (std::size_t offset = 0; offset + sizeof(input_event) <= size;
       offset += sizeof(input_event)) {
    input_event record{};
    std::memcpy(&record, data + offset, sizeof(record));
    if (record.type != EV_KEY || record.value != 1) {
      continue;
    }
    ++presses;
    const drivers::KeyBinding* binding = key_map.find(record.code);
    if (binding == nullptr) {
      ++unmapped;
    } else {
      expected.push_back(binding->command);
    }
  }
  const drivers::EvdevCounters counters = input.counters();
  check(counters.key_presses == presses);
  check(counters.unmapped_keys == unmapped);
  check(counters.short_reads == (size % sizeof(input_event) != 0 ? 1u : 0u));
  check(received.size() + counters.dropped_commands == expected.size());
  check_in_order_subset(received, expected);
  return 0;
}

}  // namespace hand_fuzz

#ifndef HAND_FUZZ_NO_ENTRY_POINT
extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return hand_fuzz::evdev_command_one_input(data, size);
}
#endif
