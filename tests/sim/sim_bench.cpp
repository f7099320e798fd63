// Costs of the simulated devices per lockstep step, and the loopback
// cannelloni round trip (not ctest timings: run by hand, see the report).
#include <benchmark/benchmark.h>

#include "can_frames.hpp"
#include "drivers/linux/cannelloni_udp_can_bus.hpp"
#include "sim/barrett_hand_emulator.hpp"
#include "sim/flock_tracker_simulator.hpp"
#include "sim/serial_pipe.hpp"
#include "sim/virtual_can_bus.hpp"

namespace {

constexpr hal::TimeNs kMs = 1'000'000;

using sim_test::frame;

// One 1 kHz RT cycle as the driver streams it: SET P to four pucks, GET P to
// the hand group, one emulator step, four packed replies drained.
void BM_EmulatorCycleWithPositionStreaming(benchmark::State& state) {
  sim::VirtualCanBus bus(2, 256);
  sim::BarrettHandEmulator emulator(bus.endpoint(1), {});
  hal::CanBus& host = bus.endpoint(0);
  host.send(frame(0x400, {0x85, 0, 2, 0}), 0);
  host.send(frame(0x405, {0x88, 0, 3, 0}), 0);
  hal::TimeNs now = 0;
  hal::CanFrame received;
  for (auto _ : state) {
    for (std::uint32_t node = 11; node <= 14; ++node) {
      host.send(frame(node, {0xB0, 0, 0x10, 0x27, 0, 0}), now);
    }
    host.send(frame(0x405, {48}), now);
    now += kMs;
    emulator.step(now);
    while (host.receive(received) == hal::Status::ok) {
      benchmark::DoNotOptimize(received);
    }
  }
}
BENCHMARK(BM_EmulatorCycleWithPositionStreaming);

void BM_VirtualBusFrameToTwoReceivers(benchmark::State& state) {
  sim::VirtualCanBus bus(3, 64);
  hal::CanFrame received;
  const hal::CanFrame sent = frame(0x566, {0x85, 0, 2, 0});
  for (auto _ : state) {
    bus.endpoint(0).send(sent, 0);
    bus.endpoint(1).receive(received);
    bus.endpoint(2).receive(received);
    benchmark::DoNotOptimize(received);
  }
}
BENCHMARK(BM_VirtualBusFrameToTwoReceivers);

class StillWrist final : public sim::WristTrajectory {
 public:
  sim::TrackerPose sensor_pose_at(hal::TimeNs) const noexcept override { return {}; }
};

// A 1 ms tracker step at 100 Hz streaming with noise: one record every tenth.
void BM_TrackerStepStreamingWithNoise(benchmark::State& state) {
  sim::SerialPipe pipe(1 << 16);
  StillWrist wrist;
  sim::FlockTrackerConfig config;
  config.position_noise_m = 0.001;
  config.angle_noise_rad = 0.001;
  config.streaming_at_power_up = true;
  sim::FlockTrackerSimulator tracker(pipe.device_end(), wrist, config);
  hal::TimeNs now = 0;
  std::uint8_t buffer[64];
  std::size_t n = 0;
  for (auto _ : state) {
    tracker.step(now);
    now += kMs;
    while (pipe.host_end().read(buffer, n) == hal::Status::ok) {
    }
  }
}
BENCHMARK(BM_TrackerStepStreamingWithNoise);

// send() on one endpoint until receive() on the other returns the frame.
void BM_CannelloniLoopbackOneWay(benchmark::State& state) {
  drivers::CannelloniUdpCanBus a;
  drivers::CannelloniUdpCanBus b;
  if (a.open({}) != hal::Status::ok || b.open({}) != hal::Status::ok) {
    state.SkipWithError("cannot open loopback UDP sockets");
    return;
  }
  a.set_remote_port(b.local_port());
  const hal::CanFrame sent = frame(0x405, {0xAA, 1, 2, 3, 4, 5, 6, 7});
  hal::CanFrame received;
  for (auto _ : state) {
    a.send(sent, 0);
    while (b.receive(received) != hal::Status::ok) {
    }
  }
}
BENCHMARK(BM_CannelloniLoopbackOneWay);

}  // namespace

BENCHMARK_MAIN();
