// Encoding and decoding of single Barrett puck frames: property GET/SET and
// replies, packed 22-bit positions, packed 14-bit torques. Pure functions,
// allocation-free, usable on the RT path and by the fuzzer.
#pragma once

#include <array>
#include <cstdint>
#include <optional>

#include "drivers/barrett/ids.hpp"
#include "hal/can_bus.hpp"

namespace drivers::barrett {

inline constexpr std::uint8_t kSetFlag = 0x80;
inline constexpr std::uint8_t kPackedTorqueHeader = 0xAA;  // 0x80 | T(42)
inline constexpr std::int32_t kPackedTorqueLimit = 8191;   // 14-bit two's complement
inline constexpr std::int32_t kPackedPositionMin = -(1 << 21);
inline constexpr std::int32_t kPackedPositionMax = (1 << 21) - 1;

enum class ValueWidth : std::uint8_t { bits16, bits32 };

// GET: DLC 1, data[0] = property ID.
hal::CanFrame encode_get(std::uint32_t can_id, std::uint8_t property_id) noexcept;

// SET: 0x80|prop, 0x00, value little-endian (DLC 4 for 16 bits, 6 for 32).
hal::CanFrame encode_set(std::uint32_t can_id, std::uint8_t property_id, std::int32_t value,
                         ValueWidth width) noexcept;

struct PropertyReply {
  std::uint8_t from_node = 0;
  std::uint8_t property_id = 0;
  std::int32_t value = 0;  // sign-extended
};

// A reply to a GET on the property-reply group: SET layout, DLC 4 or 6,
// byte 1 zero. Anything else is nullopt (count it, do not trust it).
std::optional<PropertyReply> decode_property_reply(const hal::CanFrame& frame) noexcept;

struct PackedPosition {
  std::uint8_t from_node = 0;
  std::int32_t motor_counts = 0;
  std::optional<std::int32_t> joint_counts;  // JP / secondary encoder (DLC 6)
};

// Which top bits of the first byte of a packed-position field to ignore.
// devices.md open question 1: libbarrett masks 0x3F, pyHand subtracts 0x80;
// masking both top bits accepts either puck behaviour.
inline constexpr std::uint8_t kPackedPositionTopMask = 0x3F;

// A reply to GET P on the position-reply group: DLC 3 or 6, 22-bit two's
// complement fields, big-endian inside the field.
std::optional<PackedPosition> decode_packed_position(const hal::CanFrame& frame) noexcept;

// Encodes one 22-bit field (the emulator's side; used by tests). Values are
// saturated to the 22-bit range; marker_bits go into the top two bits.
void encode_packed_position_field(std::int32_t counts, std::uint8_t marker_bits,
                                  std::uint8_t* out3) noexcept;

// Four torques in puck units in *slot* order (slot = PIDX - 1), saturated to
// +-8191, packed MSB-first after the 0xAA header byte. DLC 8, to the hand group.
hal::CanFrame encode_packed_torque(std::uint32_t can_id,
                                   const std::array<std::int32_t, 4>& slot_torques) noexcept;

// Inverse of encode_packed_torque (for tests and the fuzzer).
std::optional<std::array<std::int32_t, 4>> decode_packed_torque(
    const hal::CanFrame& frame) noexcept;

// Any frame a puck can send, classified (the fuzzer's entry point).
enum class FrameKind : std::uint8_t { property_reply, packed_position, unexpected };
struct DecodedFrame {
  FrameKind kind = FrameKind::unexpected;
  PropertyReply property{};
  PackedPosition position{};
};
DecodedFrame decode_puck_frame(const hal::CanFrame& frame) noexcept;

}  // namespace drivers::barrett
