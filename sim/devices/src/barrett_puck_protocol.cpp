// Payload codecs of the Barrett puck protocol (emulator side).
#include "sim/barrett_puck_protocol.hpp"

#include <algorithm>

namespace sim::barrett {

bool is_known_property(std::uint8_t id) noexcept {
  // IDs of the VERS >= 132 table in devices.md; 32-bit properties take id+1 too.
  constexpr std::uint8_t kKnown[] = {
      0,  1,  2,  3,  4,  5,  6,  7,  8,  9,  10, 11, 20, 21, 22, 25, 26, 27, 28,  29,  30,
      31, 32, 42, 43, 44, 45, 46, 47, 48, 49, 50, 51, 52, 53, 54, 55, 56, 57, 58,  59,  60,
      68, 69, 70, 71, 72, 73, 74, 77, 78, 79, 80, 81, 82, 85, 86, 90, 96, 97, 100, 106, 108};
  return std::find(std::begin(kKnown), std::end(kKnown), id) != std::end(kKnown);
}

hal::CanFrame encode_property_frame(std::uint32_t can_id, std::uint8_t property_id,
                                    std::int32_t value) noexcept {
  hal::CanFrame frame;
  frame.id = can_id;
  const auto bits = static_cast<std::uint32_t>(value);
  frame.data[0] = static_cast<std::uint8_t>(kSetFlag | property_id);
  frame.data[1] = 0;
  frame.data[2] = static_cast<std::uint8_t>(bits & 0xFFu);
  frame.data[3] = static_cast<std::uint8_t>((bits >> 8) & 0xFFu);
  if (is_32_bit_property(property_id)) {
    frame.data[4] = static_cast<std::uint8_t>((bits >> 16) & 0xFFu);
    frame.data[5] = static_cast<std::uint8_t>((bits >> 24) & 0xFFu);
    frame.dlc = 6;
  } else {
    frame.dlc = 4;
  }
  return frame;
}

void encode_packed_position_field(std::int32_t counts, bool high_bit, std::uint8_t* out) noexcept {
  constexpr std::int32_t kMax = (1 << 21) - 1;
  constexpr std::int32_t kMin = -(1 << 21);
  const auto bits = static_cast<std::uint32_t>(std::clamp(counts, kMin, kMax)) & 0x3FFFFFu;
  out[0] = static_cast<std::uint8_t>(((bits >> 16) & 0x3Fu) | (high_bit ? 0x80u : 0u));
  out[1] = static_cast<std::uint8_t>((bits >> 8) & 0xFFu);
  out[2] = static_cast<std::uint8_t>(bits & 0xFFu);
}

std::int32_t decode_packed_torque_slot(const hal::CanFrame& frame, std::uint8_t slot) noexcept {
  std::uint64_t bits = 0;  // data[1..7] as one 56-bit big-endian number
  for (std::size_t i = 1; i < 8; ++i) {
    bits = (bits << 8) | frame.data[i];
  }
  const unsigned shift = 56u - 14u * slot;
  const auto raw = static_cast<std::int32_t>((bits >> shift) & 0x3FFFu);
  return raw >= 0x2000 ? raw - 0x4000 : raw;
}

}  // namespace sim::barrett
