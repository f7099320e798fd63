// Timing of the RT-path protocol code: Flock parsing per byte, Barrett frame
// decoding, and one HandLink cycle (4 position replies in, 4 SET P + GET P out).
#include <benchmark/benchmark.h>

#include <array>
#include <vector>

#include "drivers/barrett/frame_codec.hpp"
#include "drivers/barrett/hand_link.hpp"
#include "drivers/flock/record_parser.hpp"
#include "flock_test_records.hpp"

namespace {

class LoopbackRingBus final : public hal::CanBus {
 public:
  hal::Status send(const hal::CanFrame&, hal::TimeNs) noexcept override {
    ++sent;
    return hal::Status::ok;
  }
  hal::Status receive(hal::CanFrame& frame) noexcept override {
    if (head == count) {
      return hal::Status::would_block;
    }
    frame = frames[head++];
    return hal::Status::ok;
  }
  hal::Status set_filters(std::span<const hal::CanFilter>) noexcept override {
    return hal::Status::ok;
  }
  hal::CanBusState state() const noexcept override { return hal::CanBusState::error_active; }
  hal::CanCounters counters() const noexcept override { return {}; }

  std::array<hal::CanFrame, 4> frames{};
  std::size_t head = 0;
  std::size_t count = 0;
  std::uint64_t sent = 0;
};

class CountingClock final : public hal::Clock {
 public:
  hal::TimeNs now_ns() const noexcept override { return now; }
  hal::Status sleep_until_ns(hal::TimeNs) noexcept override { return hal::Status::ok; }
  hal::TimeNs now = 0;
};

void BM_FlockParserPerByte(benchmark::State& state) {
  std::vector<std::uint8_t> stream;
  for (int i = 0; i < 100; ++i) {
    const auto record = test_flock::record_bytes(
        test_flock::position_angles_words(i * 0.1, 2, 3, i, -i, 0.5 * i, 36));
    stream.insert(stream.end(), record.begin(), record.end());
  }
  drivers::flock::RecordParser parser;
  std::uint64_t records = 0;
  for (auto _ : state) {
    for (std::uint8_t byte : stream) {
      records += parser.push(byte) ? 1 : 0;
    }
  }
  benchmark::DoNotOptimize(records);
  state.SetBytesProcessed(state.iterations() * static_cast<std::int64_t>(stream.size()));
}
BENCHMARK(BM_FlockParserPerByte);

void BM_DecodePuckFrame(benchmark::State& state) {
  hal::CanFrame frame;
  frame.id = drivers::barrett::id_from_node_to_group(12, drivers::barrett::kGroupPositionReply);
  frame.dlc = 6;
  drivers::barrett::encode_packed_position_field(-123456, 0x80, frame.data.data());
  drivers::barrett::encode_packed_position_field(4567, 0x80, frame.data.data() + 3);
  for (auto _ : state) {
    benchmark::DoNotOptimize(drivers::barrett::decode_puck_frame(frame));
  }
}
BENCHMARK(BM_DecodePuckFrame);

void BM_HandLinkCycle(benchmark::State& state) {
  LoopbackRingBus bus;
  CountingClock clock;
  for (std::uint8_t i = 0; i < 4; ++i) {
    hal::CanFrame& frame = bus.frames[i];
    frame.id = drivers::barrett::id_from_node_to_group(static_cast<std::uint8_t>(11 + i),
                                                       drivers::barrett::kGroupPositionReply);
    frame.dlc = 3;
    drivers::barrett::encode_packed_position_field(10000 * i, 0x80, frame.data.data());
  }
  drivers::barrett::HandLink link(bus, clock, drivers::barrett::property_table_for_version(175),
                                  {});
  drivers::barrett::HandJointTargets targets;
  targets.finger_inner_rad = {0.5, 0.6, 0.7};
  targets.spread_rad = 0.3;
  for (auto _ : state) {
    bus.head = 0;
    bus.count = 4;
    clock.now += 1'000'000;
    link.poll();
    benchmark::DoNotOptimize(link.joint_state());
    benchmark::DoNotOptimize(link.check_faults());
    link.send_joint_targets(targets);
    link.request_positions();
  }
}
BENCHMARK(BM_HandLinkCycle);

}  // namespace

BENCHMARK_MAIN();
