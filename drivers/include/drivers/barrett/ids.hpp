// Barrett CAN addressing: 11-bit IDs laid out as G FFFFF TTTTT (group flag,
// sender node, receiver node or group). The host is node 0.
#pragma once

#include <array>
#include <cstdint>
#include <optional>

namespace drivers::barrett {

inline constexpr std::uint32_t kGroupFlag = 0x400;
inline constexpr std::uint32_t kFromMask = 0x3E0;
inline constexpr std::uint32_t kToMask = 0x01F;
inline constexpr unsigned kFromShift = 5;
inline constexpr std::uint8_t kHostNode = 0;
inline constexpr std::uint8_t kMaxNode = 31;

// Nodes of the hand's motor pucks.
inline constexpr std::uint8_t kNodeF1 = 11;
inline constexpr std::uint8_t kNodeF2 = 12;
inline constexpr std::uint8_t kNodeF3 = 13;
inline constexpr std::uint8_t kNodeSpread = 14;

// Groups the pucks listen to or answer on.
inline constexpr std::uint8_t kGroupWholeBus = 0;
inline constexpr std::uint8_t kGroupPositionReply = 3;
inline constexpr std::uint8_t kGroupHand = 5;
inline constexpr std::uint8_t kGroupPropertyReply = 6;
inline constexpr std::uint8_t kGroupSecondaryEncoderReply = 7;

// The hand's four motors, in the order every per-puck array uses.
enum class Puck : std::uint8_t { f1 = 0, f2 = 1, f3 = 2, spread = 3 };
inline constexpr std::size_t kPuckCount = 4;
inline constexpr std::array<Puck, kPuckCount> kAllPucks{Puck::f1, Puck::f2, Puck::f3, Puck::spread};

constexpr std::size_t index_of(Puck puck) noexcept {
  return static_cast<std::size_t>(puck);
}
constexpr std::uint8_t node_of(Puck puck) noexcept {
  return static_cast<std::uint8_t>(kNodeF1 + static_cast<std::uint8_t>(puck));
}
constexpr std::optional<Puck> puck_of_node(std::uint8_t node) noexcept {
  if (node < kNodeF1 || node > kNodeSpread) {
    return std::nullopt;
  }
  return static_cast<Puck>(node - kNodeF1);
}

// Host to one node: the node number is the ID.
constexpr std::uint32_t id_to_node(std::uint8_t node) noexcept {
  return node & kToMask;
}
// Host to a group.
constexpr std::uint32_t id_to_group(std::uint8_t group) noexcept {
  return kGroupFlag | (group & kToMask);
}
// What a puck sends: pucks always address a group.
constexpr std::uint32_t id_from_node_to_group(std::uint8_t node, std::uint8_t group) noexcept {
  return kGroupFlag | ((static_cast<std::uint32_t>(node) << kFromShift) & kFromMask) |
         (group & kToMask);
}

struct DecodedId {
  bool to_group = false;
  std::uint8_t from_node = 0;
  std::uint8_t to = 0;  // node or group number
};

constexpr DecodedId decode_id(std::uint32_t id) noexcept {
  return DecodedId{(id & kGroupFlag) != 0,
                   static_cast<std::uint8_t>((id & kFromMask) >> kFromShift),
                   static_cast<std::uint8_t>(id & kToMask)};
}

}  // namespace drivers::barrett
