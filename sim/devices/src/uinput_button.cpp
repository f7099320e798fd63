// uinput device set-up and key presses; see the header.
#include "sim/uinput_button.hpp"

#include <fcntl.h>
#include <linux/uinput.h>
#include <sys/ioctl.h>
#include <unistd.h>

#include <array>
#include <cerrno>
#include <chrono>
#include <cstring>
#include <filesystem>
#include <thread>

#include "hal/errno_text.hpp"

namespace sim {

namespace {

bool write_event(int fd, std::uint16_t type, std::uint16_t code, std::int32_t value) noexcept {
  input_event event{};
  event.type = type;
  event.code = code;
  event.value = value;
  return ::write(fd, &event, sizeof event) == static_cast<ssize_t>(sizeof event);
}

}  // namespace

UinputButton::~UinputButton() {
  if (fd_ >= 0) {
    (void)::ioctl(fd_, UI_DEV_DESTROY);
    ::close(fd_);
  }
}

bool UinputButton::open(std::span<const std::uint16_t> keys, std::string& error) {
  fd_ = ::open("/dev/uinput", O_WRONLY | O_NONBLOCK | O_CLOEXEC);
  if (fd_ < 0) {
    error = "/dev/uinput: " + hal::errno_text(errno) + " (is the uinput module loaded?)";
    return false;
  }
  if (::ioctl(fd_, UI_SET_EVBIT, EV_KEY) != 0) {
    error = "uinput UI_SET_EVBIT: " + hal::errno_text(errno);
    return false;
  }
  for (const std::uint16_t key : keys) {
    if (::ioctl(fd_, UI_SET_KEYBIT, static_cast<int>(key)) != 0) {
      error = "uinput UI_SET_KEYBIT " + std::to_string(key) + ": " + hal::errno_text(errno);
      return false;
    }
  }
  uinput_setup setup{};
  setup.id.bustype = BUS_VIRTUAL;
  setup.id.vendor = 0x1;
  setup.id.product = 0x1;
  std::strncpy(setup.name, "handsim-pucks scripted user button", UINPUT_MAX_NAME_SIZE - 1);
  if (::ioctl(fd_, UI_DEV_SETUP, &setup) != 0 || ::ioctl(fd_, UI_DEV_CREATE) != 0) {
    error = "uinput device creation: " + hal::errno_text(errno);
    return false;
  }
  return find_event_device(error);
}

bool UinputButton::find_event_device(std::string& error) {
  std::array<char, 64> sysname{};
  if (::ioctl(fd_, UI_GET_SYSNAME(sysname.size()), sysname.data()) < 0) {
    error = "uinput UI_GET_SYSNAME: " + hal::errno_text(errno);
    return false;
  }
  const std::string input_dir = "/sys/devices/virtual/input/" + std::string(sysname.data());
  // evdev binds the new device and devtmpfs makes its node shortly after
  // UI_DEV_CREATE returns: wait a little for both.
  for (int attempt = 0; attempt < 200; ++attempt) {
    std::error_code listing_error;  // the folder may not exist yet: try again
    for (const auto& entry : std::filesystem::directory_iterator(input_dir, listing_error)) {
      const std::string name = entry.path().filename().string();
      if (name.starts_with("event")) {
        event_path_ = "/dev/input/" + name;
      }
    }
    if (!event_path_.empty() && ::access(event_path_.c_str(), F_OK) == 0) {
      return true;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  error = "no evdev node for " + input_dir + " (is the evdev module loaded?)";
  return false;
}

bool UinputButton::press(std::uint16_t key) noexcept {
  return fd_ >= 0 && write_event(fd_, EV_KEY, key, 1) && write_event(fd_, EV_SYN, SYN_REPORT, 0) &&
         write_event(fd_, EV_KEY, key, 0) && write_event(fd_, EV_SYN, SYN_REPORT, 0);
}

}  // namespace sim
