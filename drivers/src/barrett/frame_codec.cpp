// Byte layouts from devices.md §A "Payloads".
#include "drivers/barrett/frame_codec.hpp"

#include <algorithm>

namespace drivers::barrett {
namespace {

constexpr std::int32_t sign_extend(std::uint32_t value, unsigned bits) noexcept {
  const std::uint32_t sign_bit = 1U << (bits - 1);
  const std::uint32_t field = value & ((1U << bits) - 1U);
  return static_cast<std::int32_t>(field ^ sign_bit) - static_cast<std::int32_t>(sign_bit);
}

std::int32_t decode_position_field(const std::uint8_t* bytes) noexcept {
  const std::uint32_t raw = (static_cast<std::uint32_t>(bytes[0] & kPackedPositionTopMask) << 16) |
                            (static_cast<std::uint32_t>(bytes[1]) << 8) | bytes[2];
  return sign_extend(raw, 22);
}

bool is_standard_data_frame(const hal::CanFrame& frame) noexcept {
  return !frame.extended && !frame.remote && frame.dlc <= 8 && frame.id <= 0x7FF;
}

}  // namespace

hal::CanFrame encode_get(std::uint32_t can_id, std::uint8_t property_id) noexcept {
  hal::CanFrame frame;
  frame.id = can_id;
  frame.dlc = 1;
  frame.data[0] = static_cast<std::uint8_t>(property_id & 0x7F);
  return frame;
}

hal::CanFrame encode_set(std::uint32_t can_id, std::uint8_t property_id, std::int32_t value,
                         ValueWidth width) noexcept {
  hal::CanFrame frame;
  frame.id = can_id;
  frame.data[0] = static_cast<std::uint8_t>(kSetFlag | (property_id & 0x7F));
  frame.data[1] = 0;
  const auto bits = static_cast<std::uint32_t>(value);
  frame.data[2] = static_cast<std::uint8_t>(bits & 0xFF);
  frame.data[3] = static_cast<std::uint8_t>((bits >> 8) & 0xFF);
  if (width == ValueWidth::bits32) {
    frame.data[4] = static_cast<std::uint8_t>((bits >> 16) & 0xFF);
    frame.data[5] = static_cast<std::uint8_t>((bits >> 24) & 0xFF);
    frame.dlc = 6;
  } else {
    frame.dlc = 4;
  }
  return frame;
}

std::optional<PropertyReply> decode_property_reply(const hal::CanFrame& frame) noexcept {
  if (!is_standard_data_frame(frame)) {
    return std::nullopt;
  }
  const DecodedId id = decode_id(frame.id);
  if (!id.to_group || id.to != kGroupPropertyReply) {
    return std::nullopt;
  }
  if ((frame.dlc != 4 && frame.dlc != 6) || frame.data[1] != 0 || (frame.data[0] & kSetFlag) == 0) {
    return std::nullopt;
  }
  std::uint32_t raw =
      static_cast<std::uint32_t>(frame.data[2]) | (static_cast<std::uint32_t>(frame.data[3]) << 8);
  std::int32_t value = sign_extend(raw, 16);
  if (frame.dlc == 6) {
    raw |= (static_cast<std::uint32_t>(frame.data[4]) << 16) |
           (static_cast<std::uint32_t>(frame.data[5]) << 24);
    value = static_cast<std::int32_t>(raw);
  }
  return PropertyReply{id.from_node, static_cast<std::uint8_t>(frame.data[0] & 0x7F), value};
}

std::optional<PackedPosition> decode_packed_position(const hal::CanFrame& frame) noexcept {
  if (!is_standard_data_frame(frame)) {
    return std::nullopt;
  }
  const DecodedId id = decode_id(frame.id);
  if (!id.to_group || id.to != kGroupPositionReply || (frame.dlc != 3 && frame.dlc != 6)) {
    return std::nullopt;
  }
  PackedPosition position;
  position.from_node = id.from_node;
  position.motor_counts = decode_position_field(&frame.data[0]);
  if (frame.dlc == 6) {
    position.joint_counts = decode_position_field(&frame.data[3]);
  }
  return position;
}

void encode_packed_position_field(std::int32_t counts, std::uint8_t marker_bits,
                                  std::uint8_t* out3) noexcept {
  const auto clamped =
      static_cast<std::uint32_t>(std::clamp(counts, kPackedPositionMin, kPackedPositionMax));
  out3[0] =
      static_cast<std::uint8_t>(((clamped >> 16) & kPackedPositionTopMask) | (marker_bits & 0xC0));
  out3[1] = static_cast<std::uint8_t>((clamped >> 8) & 0xFF);
  out3[2] = static_cast<std::uint8_t>(clamped & 0xFF);
}

hal::CanFrame encode_packed_torque(std::uint32_t can_id,
                                   const std::array<std::int32_t, 4>& slot_torques) noexcept {
  hal::CanFrame frame;
  frame.id = can_id;
  frame.dlc = 8;
  frame.data[0] = kPackedTorqueHeader;
  // 56 bits of payload: four 14-bit fields, MSB first, starting at data[1].
  std::uint64_t packed = 0;
  for (std::int32_t torque : slot_torques) {
    const std::int32_t saturated = std::clamp(torque, -kPackedTorqueLimit, kPackedTorqueLimit);
    packed = (packed << 14) |
             (static_cast<std::uint64_t>(static_cast<std::uint32_t>(saturated)) & 0x3FFFU);
  }
  for (std::size_t byte = 0; byte < 7; ++byte) {
    frame.data[1 + byte] = static_cast<std::uint8_t>((packed >> (8 * (6 - byte))) & 0xFF);
  }
  return frame;
}

std::optional<std::array<std::int32_t, 4>> decode_packed_torque(
    const hal::CanFrame& frame) noexcept {
  if (!is_standard_data_frame(frame) || frame.dlc != 8 || frame.data[0] != kPackedTorqueHeader) {
    return std::nullopt;
  }
  std::uint64_t packed = 0;
  for (std::size_t byte = 0; byte < 7; ++byte) {
    packed = (packed << 8) | frame.data[1 + byte];
  }
  std::array<std::int32_t, 4> torques{};
  for (std::size_t slot = 0; slot < 4; ++slot) {
    const auto field = static_cast<std::uint32_t>((packed >> (14 * (3 - slot))) & 0x3FFFU);
    torques[slot] = sign_extend(field, 14);
  }
  return torques;
}

DecodedFrame decode_puck_frame(const hal::CanFrame& frame) noexcept {
  DecodedFrame decoded;
  if (auto reply = decode_property_reply(frame)) {
    decoded.kind = FrameKind::property_reply;
    decoded.property = *reply;
  } else if (auto position = decode_packed_position(frame)) {
    decoded.kind = FrameKind::packed_position;
    decoded.position = *position;
  }
  return decoded;
}

}  // namespace drivers::barrett
