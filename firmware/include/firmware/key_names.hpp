// Linux input key names accepted in the configuration (input.close_key,
// input.open_key): letters, digits, a few named keys, F1-F12 and buttons.
#pragma once

#include <cstdint>
#include <optional>
#include <string_view>

namespace firmware {

std::optional<std::uint16_t> key_code_from_name(std::string_view name) noexcept;

}  // namespace firmware
