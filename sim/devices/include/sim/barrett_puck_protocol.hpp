// Barrett puck protocol facts as the emulator sees them (devices.md §A):
// node and group addressing, the property table for firmware VERS >= 132,
// CMD and MODE values, and the frame payload codecs. Written independently of
// drivers/barrett so that the emulator cross-checks the driver.
#pragma once

#include <cstddef>
#include <cstdint>

#include "hal/can_bus.hpp"

namespace sim::barrett {

constexpr std::uint32_t kGroupFlag = 0x400;
constexpr std::uint32_t kFromMask = 0x3E0;
constexpr std::uint32_t kToMask = 0x1F;
constexpr std::uint8_t kHostNode = 0;
constexpr std::uint8_t kFirstHandNode = 11;  // F1; F2 = 12, F3 = 13, spread = 14
constexpr std::size_t kPuckCount = 4;
constexpr std::size_t kSpreadIndex = 3;

constexpr std::uint8_t kGroupWholeBus = 0;
constexpr std::uint8_t kGroupPositionReply = 3;
constexpr std::uint8_t kGroupHand = 5;
constexpr std::uint8_t kGroupPropertyReply = 6;

// ID of a frame a puck sends to a group: 0x400 | (node << 5) | group.
constexpr std::uint32_t puck_to_group_id(std::uint8_t node, std::uint8_t group) noexcept {
  return kGroupFlag | (static_cast<std::uint32_t>(node) << 5) | group;
}

// Property IDs for VERS >= 132 (unchanged through 175+).
namespace prop {
constexpr std::uint8_t VERS = 0, ROLE = 1, SN = 2, ID = 3, ERROR = 4, STAT = 5, ADDR = 6, VALUE = 7,
                       MODE = 8, TEMP = 9, LOCK_OR_LOAD = 10, OTEMP = 11, THERM = 20, VBUS = 21,
                       IMOTOR = 22, SG = 25, GRPA = 26, GRPB = 27, GRPC = 28, CMD = 29, SAVE = 30,
                       LOAD = 31, DEF = 32, T = 42, MT = 43, V = 44, MV = 45, MCV = 46, MOV = 47,
                       P = 48, DP = 50, E = 52, OT = 54, CT = 56, M = 58, DS = 60, CTS = 68,
                       PIDX = 70, HSG = 71, LSG = 72, IVEL = 73, IOFF = 74, HOLD = 77, TSTOP = 78,
                       KP = 79, KD = 80, KI = 81, ACCEL = 82, JIDX = 85, IPNM = 86, POLES = 90,
                       JP = 96, TIE = 100, TACT = 106, IHIT = 108;
}  // namespace prop

constexpr std::size_t kPropertyCount = 128;
// Monitor firmware (STAT = 0) answers only IDs 0..10.
constexpr std::uint8_t kLastMonitorProperty = 10;
constexpr std::uint16_t kFirstSupportedFirmware = 132;

constexpr bool is_32_bit_property(std::uint8_t id) noexcept {
  return id == prop::P || id == prop::DP || id == prop::E || id == prop::OT || id == prop::CT ||
         id == prop::M || id == prop::CTS || id == prop::JP;
}

// True for the IDs of the VERS >= 132 table (including the upper halves of the
// 32-bit properties, which are not addressed on their own).
bool is_known_property(std::uint8_t id) noexcept;

namespace cmd {
constexpr std::int32_t RESET = 2, HI = 13, IC = 14, IO = 15, TC = 16, TO = 17, C = 18, M = 19,
                       O = 20, T = 21;
}

enum class Mode : std::int32_t {
  idle = 0,
  duty = 1,
  torque = 2,
  pid = 3,
  velocity = 4,
  trapezoidal = 5
};

enum class Stat : std::int32_t { monitor = 0, ready = 2 };

constexpr std::uint8_t kSetFlag = 0x80;
constexpr std::uint8_t kPackedTorqueMarker = kSetFlag | prop::T;  // 0xAA
constexpr std::int32_t kPackedTorqueLimit = 8191;

// Property reply / SET layout: 0x80|id, 0, value little-endian (DLC 4 or 6).
hal::CanFrame encode_property_frame(std::uint32_t can_id, std::uint8_t property_id,
                                    std::int32_t value) noexcept;

// One 22-bit two's-complement field, big-endian; bits 21..16 in the low six
// bits of the first byte, bit 7 of that byte set when high_bit is true.
void encode_packed_position_field(std::int32_t counts, bool high_bit, std::uint8_t* out) noexcept;

// Slot 1..4 of a packed torque frame (14-bit two's complement, MSB first from
// data[1]).
std::int32_t decode_packed_torque_slot(const hal::CanFrame& frame, std::uint8_t slot) noexcept;

}  // namespace sim::barrett
