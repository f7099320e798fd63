// What the interaction state machine asks of the hand in one cycle; the RT
// loop passes it through the safety envelope to the HandActuator.
#pragma once

#include <array>
#include <cstdint>

#include "firmware/hand_limits.hpp"

namespace firmware {

enum class HandCommandKind : std::uint8_t {
  none,      // send nothing this cycle (a close or hold is being executed by the hand)
  position,  // track targets_rad
  close,     // close with torque stop at torque_nm
  hold,      // hold the present posture
};

struct HandCommand {
  HandCommandKind kind = HandCommandKind::none;
  std::array<double, kMaxHandDofs> targets_rad{};
  double torque_nm = 0.0;
};

}  // namespace firmware
