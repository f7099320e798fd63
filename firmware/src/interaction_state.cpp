// Names of the interaction states; see interaction_state.hpp.
#include "firmware/interaction_state.hpp"

namespace firmware {

std::string_view to_string(InteractionState state) noexcept {
  switch (state) {
    case InteractionState::approach:
      return "approach";
    case InteractionState::preshape:
      return "preshape";
    case InteractionState::closing:
      return "closing";
    case InteractionState::holding:
      return "holding";
  }
  return "unknown";
}

}  // namespace firmware
