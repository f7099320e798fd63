// Fuzzes the evdev posture channel (EV_ABS records from a joystick, trigger
// or EMG adapter): any byte stream, written to a pipe and read by
// EvdevPostureChannel with two axes. Checks it against a reference reading
// of the same records (written here): every event of a configured axis
// counted, every other whole record counted as other, a trailing partial
// record one short read, and each channel's last value the last one its
// axis sent, normalised by the axis's range (never clamped: the controller
// does that). Then the writer goes, and the next poll says closed.
#include <fcntl.h>
#include <linux/input.h>
#include <unistd.h>

#include <array>
#include <cstring>
#include <optional>

#include "drivers/linux/evdev_posture_channel.hpp"
#include "drivers/linux/posix_clock.hpp"
#include "fuzz_entry_points.hpp"
#include "fuzz_support.hpp"

namespace hand_fuzz {
int evdev_posture_one_input(const std::uint8_t* data, std::size_t size) {
  if (size > kMaxPipedInput) {  // a pipe holds 64 KiB; the input is written whole first
    return 0;
  }
  // The writer stays open until everything is read, as a device's would.
  int fds[2] = {-1, -1};
  check(::pipe(fds) == 0);
  for (std::size_t written = 0; written < size;) {
    const ssize_t n = ::write(fds[1], data + written, size - written);
    check(n > 0);
    written += static_cast<std::size_t>(n);
  }
  const int read_fd = fds[0];
  const drivers::PosixClock clock;
  constexpr std::array<drivers::EvdevAxis, 2> kAxes{{{ABS_Z, 0, 255}, {ABS_RX, -512, 511}}};
  drivers::EvdevPostureChannel channel(clock, kAxes);
  channel.adopt_fd(read_fd);  // closed by the channel
  hal::PostureChannelReading reading{};
  // Each poll reads at most 64 records: bounded, whatever the input.
  for (std::size_t polls = 0; polls < size / 24 / 64 + 4; ++polls) {
    const hal::Status status = channel.poll(reading);
    check(status == hal::Status::ok || status == hal::Status::would_block);
  }
  std::array<std::optional<std::int32_t>, 2> last{};
  std::uint64_t axis_events = 0;
  std::uint64_t other_events = 0;
  for (std::size_t offset = 0; offset + sizeof(input_event) <= size;
       offset += sizeof(input_event)) {
    input_event record{};
    std::memcpy(&record, data + offset, sizeof(record));
    bool matched = false;
    for (std::size_t c = 0; c < kAxes.size() && record.type == EV_ABS; ++c) {
      if (record.code == kAxes[c].code) {
        last[c] = record.value;
        matched = true;
        break;
      }
    }
    if (matched) {
      ++axis_events;
    } else {
      ++other_events;
    }
  }
  const drivers::EvdevAxisCounters counters = channel.counters();
  check(counters.axis_events == axis_events);
  check(counters.other_events == other_events);
  check(counters.short_reads == (size % sizeof(input_event) != 0 ? 1u : 0u));
  for (std::size_t c = 0; c < kAxes.size(); ++c) {
    const bool fresh = ((reading.fresh_mask >> c) & 1U) != 0;
    check(fresh == last[c].has_value());
    if (last[c]) {
      const double span = static_cast<double>(kAxes[c].maximum) - kAxes[c].minimum;
      const double expected = (static_cast<double>(*last[c]) - kAxes[c].minimum) / span;
      check(reading.values[c] == expected);
    }
  }
  ::close(fds[1]);
  check(channel.poll(reading) == hal::Status::closed);
  return 0;
}

}  // namespace hand_fuzz

#ifndef HAND_FUZZ_NO_ENTRY_POINT
extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return hand_fuzz::evdev_posture_one_input(data, size);
}
#endif
