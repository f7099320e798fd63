// Key name -> evdev code, from linux/input-event-codes.h (the kernel's codes
// are not contiguous, hence the table).
#include "firmware/key_names.hpp"

#include <linux/input-event-codes.h>

#include <array>
#include <utility>

namespace firmware {

namespace {

using Entry = std::pair<std::string_view, std::uint16_t>;

constexpr std::array kKeys{
    Entry{"KEY_A", KEY_A},
    Entry{"KEY_B", KEY_B},
    Entry{"KEY_C", KEY_C},
    Entry{"KEY_D", KEY_D},
    Entry{"KEY_E", KEY_E},
    Entry{"KEY_F", KEY_F},
    Entry{"KEY_G", KEY_G},
    Entry{"KEY_H", KEY_H},
    Entry{"KEY_I", KEY_I},
    Entry{"KEY_J", KEY_J},
    Entry{"KEY_K", KEY_K},
    Entry{"KEY_L", KEY_L},
    Entry{"KEY_M", KEY_M},
    Entry{"KEY_N", KEY_N},
    Entry{"KEY_O", KEY_O},
    Entry{"KEY_P", KEY_P},
    Entry{"KEY_Q", KEY_Q},
    Entry{"KEY_R", KEY_R},
    Entry{"KEY_S", KEY_S},
    Entry{"KEY_T", KEY_T},
    Entry{"KEY_U", KEY_U},
    Entry{"KEY_V", KEY_V},
    Entry{"KEY_W", KEY_W},
    Entry{"KEY_X", KEY_X},
    Entry{"KEY_Y", KEY_Y},
    Entry{"KEY_Z", KEY_Z},
    Entry{"KEY_0", KEY_0},
    Entry{"KEY_1", KEY_1},
    Entry{"KEY_2", KEY_2},
    Entry{"KEY_3", KEY_3},
    Entry{"KEY_4", KEY_4},
    Entry{"KEY_5", KEY_5},
    Entry{"KEY_6", KEY_6},
    Entry{"KEY_7", KEY_7},
    Entry{"KEY_8", KEY_8},
    Entry{"KEY_9", KEY_9},
    Entry{"KEY_SPACE", KEY_SPACE},
    Entry{"KEY_ENTER", KEY_ENTER},
    Entry{"KEY_ESC", KEY_ESC},
    Entry{"KEY_UP", KEY_UP},
    Entry{"KEY_DOWN", KEY_DOWN},
    Entry{"KEY_LEFT", KEY_LEFT},
    Entry{"KEY_RIGHT", KEY_RIGHT},
    Entry{"KEY_F1", KEY_F1},
    Entry{"KEY_F2", KEY_F2},
    Entry{"KEY_F3", KEY_F3},
    Entry{"KEY_F4", KEY_F4},
    Entry{"KEY_F5", KEY_F5},
    Entry{"KEY_F6", KEY_F6},
    Entry{"KEY_F7", KEY_F7},
    Entry{"KEY_F8", KEY_F8},
    Entry{"KEY_F9", KEY_F9},
    Entry{"KEY_F10", KEY_F10},
    Entry{"KEY_F11", KEY_F11},
    Entry{"KEY_F12", KEY_F12},
    Entry{"BTN_0", BTN_0},
    Entry{"BTN_1", BTN_1},
    Entry{"BTN_2", BTN_2},
    Entry{"BTN_3", BTN_3},
    Entry{"BTN_LEFT", BTN_LEFT},
    Entry{"BTN_RIGHT", BTN_RIGHT},
    Entry{"BTN_MIDDLE", BTN_MIDDLE},
    Entry{"BTN_TRIGGER", BTN_TRIGGER},
};

constexpr std::array kAxes{
    Entry{"ABS_X", ABS_X},
    Entry{"ABS_Y", ABS_Y},
    Entry{"ABS_Z", ABS_Z},
    Entry{"ABS_RX", ABS_RX},
    Entry{"ABS_RY", ABS_RY},
    Entry{"ABS_RZ", ABS_RZ},
    Entry{"ABS_THROTTLE", ABS_THROTTLE},
    Entry{"ABS_RUDDER", ABS_RUDDER},
    Entry{"ABS_WHEEL", ABS_WHEEL},
    Entry{"ABS_GAS", ABS_GAS},
    Entry{"ABS_BRAKE", ABS_BRAKE},
    Entry{"ABS_MISC", ABS_MISC},
};

template <std::size_t N>
std::optional<std::uint16_t> find_code(const std::array<Entry, N>& table,
                                       std::string_view name) noexcept {
  for (const auto& [entry_name, code] : table) {
    if (entry_name == name) {
      return code;
    }
  }
  return std::nullopt;
}

}  // namespace

std::optional<std::uint16_t> abs_axis_code_from_name(std::string_view name) noexcept {
  return find_code(kAxes, name);
}

std::optional<std::uint16_t> key_code_from_name(std::string_view name) noexcept {
  return find_code(kKeys, name);
}

}  // namespace firmware
