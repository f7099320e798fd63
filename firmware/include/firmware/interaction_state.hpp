// The interaction states of paper §3 (interaction.hpp runs the machine) and
// their names as the log and the reports write them; apart so that readers
// of handctl's log (the HIL's scripted user) need not link the controller.
#pragma once

#include <cstdint>
#include <string_view>

namespace firmware {

enum class InteractionState : std::uint8_t { approach, preshape, closing, holding };

std::string_view to_string(InteractionState state) noexcept;

}  // namespace firmware
