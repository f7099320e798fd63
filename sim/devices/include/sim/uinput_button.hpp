// A virtual push-button for the HIL's scripted user: a Linux uinput device
// with the configured keys, so that handctl reads the user's "close" through
// its own evdev input as it would read a USB button. Linux only; needs
// /dev/uinput (the uinput module). Not real-time: the emulator's loop.
#pragma once

#include <cstdint>
#include <span>
#include <string>

namespace sim {

class UinputButton {
 public:
  UinputButton() = default;
  ~UinputButton();
  UinputButton(const UinputButton&) = delete;
  UinputButton& operator=(const UinputButton&) = delete;

  // Creates the device with these key codes (linux/input-event-codes.h).
  // False with error set if /dev/uinput cannot be used.
  bool open(std::span<const std::uint16_t> keys, std::string& error);

  // The evdev node the kernel made for it (/dev/input/eventN), once it exists.
  const std::string& event_device_path() const noexcept { return event_path_; }

  // A key press and release, each followed by a report (EV_SYN).
  bool press(std::uint16_t key) noexcept;

 private:
  bool find_event_device(std::string& error);

  int fd_ = -1;
  std::string event_path_;
};

}  // namespace sim
