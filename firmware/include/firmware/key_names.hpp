// Linux input names accepted in the configuration: key names (input.close_key,
// input.open_key: letters, digits, a few named keys, F1-F12 and buttons) and
// absolute axis names (posture_channel.channels[].axis: ABS_X ... ABS_BRAKE).
#pragma once

#include <cstdint>
#include <optional>
#include <string_view>

namespace firmware {

std::optional<std::uint16_t> key_code_from_name(std::string_view name) noexcept;
std::optional<std::uint16_t> abs_axis_code_from_name(std::string_view name) noexcept;

}  // namespace firmware
