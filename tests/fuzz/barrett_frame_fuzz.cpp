// Fuzzes the Barrett frame decoder: any ID, DLC, flags and payload. A frame
// the decoder accepts must re-encode to the same bytes (modulo the packed
// position's ignored top bits), and the RT HandLink must survive a stream
// of such frames with consistent counters.
#include <cstdlib>
#include <cstring>
#include <deque>

#include "drivers/barrett/frame_codec.hpp"
#include "drivers/barrett/hand_link.hpp"
#include "fuzz_entry_points.hpp"
#include "fuzz_support.hpp"

namespace hand_fuzz {
namespace {

// Frame from 11 bytes: id (2), flags/dlc (1), data (8).
hal::CanFrame frame_from(const std::uint8_t* bytes) {
  hal::CanFrame frame;
  frame.id = static_cast<std::uint32_t>(bytes[0] | (bytes[1] << 8)) & 0x7FF;
  frame.dlc = static_cast<std::uint8_t>(bytes[2] & 0x0F);  // may exceed 8: must be rejected
  frame.extended = (bytes[2] & 0x10) != 0;
  frame.remote = (bytes[2] & 0x20) != 0;
  std::memcpy(frame.data.data(), bytes + 3, 8);
  return frame;
}

void check_round_trip(const hal::CanFrame& frame) {
  const drivers::barrett::DecodedFrame decoded = drivers::barrett::decode_puck_frame(frame);
  if (decoded.kind == drivers::barrett::FrameKind::property_reply) {
    check(frame.dlc == 4 || frame.dlc == 6);
    const hal::CanFrame again =
        drivers::barrett::encode_set(frame.id, decoded.property.property_id, decoded.property.value,
                                     frame.dlc == 6 ? drivers::barrett::ValueWidth::bits32
                                                    : drivers::barrett::ValueWidth::bits16);
    check(again.dlc == frame.dlc);
    check(std::memcmp(again.data.data(), frame.data.data(), frame.dlc) == 0);
  } else if (decoded.kind == drivers::barrett::FrameKind::packed_position) {
    check(frame.dlc == 3 || frame.dlc == 6);
    const std::int32_t counts = decoded.position.motor_counts;
    check(counts >= drivers::barrett::kPackedPositionMin &&
          counts <= drivers::barrett::kPackedPositionMax);
    std::uint8_t field[3];
    drivers::barrett::encode_packed_position_field(counts, 0, field);
    check((field[0] & 0x3F) == (frame.data[0] & 0x3F));
    check(field[1] == frame.data[1] && field[2] == frame.data[2]);
    check(decoded.position.joint_counts.has_value() == (frame.dlc == 6));
  }
  if (frame.dlc > 8 || frame.extended || frame.remote) {
    check(decoded.kind == drivers::barrett::FrameKind::unexpected);
  }
  if (const auto torques = drivers::barrett::decode_packed_torque(frame)) {
    const hal::CanFrame again = drivers::barrett::encode_packed_torque(frame.id, *torques);
    // -8192 saturates to -8191 on the way back; everything else round-trips.
    bool has_min = false;
    for (std::int32_t t : *torques) {
      has_min = has_min || t == -8192;
    }
    if (!has_min) {
      check(std::memcmp(again.data.data(), frame.data.data(), 8) == 0);
    }
  }
}

class ReplayBus final : public hal::CanBus {
 public:
  std::deque<hal::CanFrame> frames;
  hal::Status send(const hal::CanFrame&, hal::TimeNs) noexcept override { return hal::Status::ok; }
  hal::Status receive(hal::CanFrame& frame) noexcept override {
    if (frames.empty()) {
      return hal::Status::would_block;
    }
    frame = frames.front();
    frames.pop_front();
    return hal::Status::ok;
  }
  hal::Status set_filters(std::span<const hal::CanFilter>) noexcept override {
    return hal::Status::ok;
  }
  hal::CanBusState state() const noexcept override { return hal::CanBusState::error_active; }
  hal::CanCounters counters() const noexcept override { return {}; }
};

class FixedClock final : public hal::Clock {
 public:
  hal::TimeNs now_ns() const noexcept override { return 0; }
  hal::Status sleep_until_ns(hal::TimeNs) noexcept override { return hal::Status::ok; }
};

}  // namespace

int barrett_frame_one_input(const std::uint8_t* data, std::size_t size) {
  constexpr std::size_t kFrameBytes = 11;
  ReplayBus bus;
  for (std::size_t offset = 0; offset + kFrameBytes <= size; offset += kFrameBytes) {
    const hal::CanFrame frame = frame_from(data + offset);
    check_round_trip(frame);
    bus.frames.push_back(frame);
  }
  FixedClock clock;
  drivers::barrett::HandLink link(bus, clock, drivers::barrett::property_table_for_version(175),
                                  drivers::barrett::HandLinkConfig{});
  const std::size_t total = bus.frames.size();
  std::size_t taken = 0;
  while (true) {
    const std::size_t got = link.poll();
    if (got == 0) {
      break;
    }
    taken += got;
  }
  check(taken == total);
  const drivers::barrett::HandLinkCounters& counters = link.counters();
  check(counters.frames_received == total);
  check(counters.position_replies + counters.strain_replies + counters.other_property_replies +
            counters.unexpected_frames ==
        total);
  (void)link.joint_state();
  return 0;
}

}  // namespace hand_fuzz

#ifndef HAND_FUZZ_NO_ENTRY_POINT
extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return hand_fuzz::barrett_frame_one_input(data, size);
}
#endif
