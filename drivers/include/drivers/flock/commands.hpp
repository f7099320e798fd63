// Flock of Birds RS-232 command bytes (devices.md §D "Commands",
// "Parameters"). Each encoder writes into a caller buffer and returns the
// number of bytes.
#pragma once

#include <array>
#include <cstdint>
#include <span>

namespace drivers::flock {

enum class RecordFormat : std::uint8_t { position_angles, position_matrix };

inline constexpr std::uint8_t kCommandPoint = 'B';
inline constexpr std::uint8_t kCommandStream = '@';
inline constexpr std::uint8_t kCommandRun = 'F';
inline constexpr std::uint8_t kCommandSleep = 'G';
inline constexpr std::uint8_t kCommandPositionAngles = 'Y';
inline constexpr std::uint8_t kCommandPositionMatrix = 'Z';
inline constexpr std::uint8_t kCommandExamineValue = 'O';
inline constexpr std::uint8_t kCommandChangeValue = 'P';

inline constexpr std::uint8_t kParameterPositionScaling = 3;
inline constexpr std::uint8_t kParameterAutoConfigure = 50;

// Words per record (each word two bytes, LS byte first).
constexpr std::size_t words_per_record(RecordFormat format) noexcept {
  return format == RecordFormat::position_angles ? 6 : 12;
}

constexpr std::uint8_t format_command(RecordFormat format) noexcept {
  return format == RecordFormat::position_angles ? kCommandPositionAngles : kCommandPositionMatrix;
}

using CommandBytes = std::array<std::uint8_t, 4>;
struct EncodedCommand {
  CommandBytes bytes{};
  std::size_t size = 0;
  std::span<const std::uint8_t> view() const noexcept { return {bytes.data(), size}; }
};

EncodedCommand encode_single(std::uint8_t command) noexcept;

// CHANGE VALUE POSITION SCALING: 0 = 36 in, 1 = 72 in (data word, LS first).
// The 144-inch range belongs to the extended-range transmitter and has no
// scaling code here: the caller skips the command and only parses with 144.
EncodedCommand encode_position_scaling(bool range_72_in) noexcept;

// CHANGE VALUE FBB AUTO-CONFIGURE for a Flock of bird_count units.
EncodedCommand encode_auto_configure(std::uint8_t bird_count) noexcept;

}  // namespace drivers::flock
