#include "drivers/flock/commands.hpp"

namespace drivers::flock {

EncodedCommand encode_single(std::uint8_t command) noexcept {
  EncodedCommand encoded;
  encoded.bytes[0] = command;
  encoded.size = 1;
  return encoded;
}

EncodedCommand encode_position_scaling(bool range_72_in) noexcept {
  EncodedCommand encoded;
  encoded.bytes = {kCommandChangeValue, kParameterPositionScaling,
                   static_cast<std::uint8_t>(range_72_in ? 1 : 0), 0};
  encoded.size = 4;
  return encoded;
}

EncodedCommand encode_auto_configure(std::uint8_t bird_count) noexcept {
  EncodedCommand encoded;
  encoded.bytes = {kCommandChangeValue, kParameterAutoConfigure, bird_count, 0};
  encoded.size = 3;
  return encoded;
}

}  // namespace drivers::flock
