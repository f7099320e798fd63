// Fuzzes the cannelloni v2 datagram decoder (bytes from the network): any
// datagram. Checks that a malformed or non-data datagram yields no frames;
// that every decoded frame is a valid classic CAN frame (DLC <= 8, an 11-bit
// ID unless extended or an error frame, no data in a remote frame); and that
// a datagram of only data frames survives a round trip: encoding the
// decoded frames with its sequence number and decoding that gives the same
// frames back.
#include <array>
#include <cstdlib>
#include <span>

#include "drivers/linux/cannelloni_udp_can_bus.hpp"
#include "fuzz_entry_points.hpp"
#include "fuzz_support.hpp"

namespace hand_fuzz {
namespace {

bool same_frame(const hal::CanFrame& a, const hal::CanFrame& b) {
  if (a.id != b.id || a.dlc != b.dlc || a.extended != b.extended || a.remote != b.remote) {
    return false;
  }
  for (std::size_t i = 0; i < (a.remote ? 0u : a.dlc); ++i) {
    if (a.data[i] != b.data[i]) {
      return false;
    }
  }
  return true;
}

}  // namespace

int cannelloni_datagram_one_input(const std::uint8_t* data, std::size_t size) {
  std::array<drivers::CannelloniFrame, 32> decoded{};
  drivers::CannelloniDecodeInfo info;
  const drivers::CannelloniDecodeStatus status =
      drivers::decode_cannelloni_datagram(std::span<const std::uint8_t>(data, size), decoded, info);
  if (status != drivers::CannelloniDecodeStatus::ok) {
    check(info.frame_count == 0);
    return 0;
  }
  check(info.frame_count <= decoded.size());
  bool only_data_frames = info.fd_frames_skipped == 0;
  std::array<hal::CanFrame, 32> frames{};
  for (std::size_t i = 0; i < info.frame_count; ++i) {
    const hal::CanFrame& frame = decoded[i].frame;
    check(frame.dlc <= 8);
    check(frame.id <= (frame.extended || decoded[i].error_frame ? 0x1FFFFFFFu : 0x7FFu));
    if (frame.remote) {
      for (std::uint8_t byte : frame.data) {
        check(byte == 0);
      }
    }
    only_data_frames = only_data_frames && !decoded[i].error_frame;
    frames[i] = frame;
  }
  if (!only_data_frames) {
    return 0;
  }
  std::array<std::uint8_t, 5 + 32 * 13> encoded{};
  const std::size_t encoded_size = drivers::encode_cannelloni_datagram(
      std::span<const hal::CanFrame>(frames.data(), info.frame_count), info.sequence, encoded);
  check(encoded_size > 0);
  std::array<drivers::CannelloniFrame, 32> again{};
  drivers::CannelloniDecodeInfo again_info;
  check(drivers::decode_cannelloni_datagram(
            std::span<const std::uint8_t>(encoded.data(), encoded_size), again, again_info) ==
        drivers::CannelloniDecodeStatus::ok);
  check(again_info.sequence == info.sequence && again_info.frame_count == info.frame_count);
  for (std::size_t i = 0; i < info.frame_count; ++i) {
    check(!again[i].error_frame && same_frame(again[i].frame, frames[i]));
  }
  return 0;
}

}  // namespace hand_fuzz

#ifndef HAND_FUZZ_NO_ENTRY_POINT
extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return hand_fuzz::cannelloni_datagram_one_input(data, size);
}
#endif
