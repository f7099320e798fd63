// Bad input is counted and survived (DESIGN.md §6): random CAN frames at the
// puck emulator and random command bytes at the tracker simulator, from fixed
// seeds, never crash, hang or corrupt what the devices answer afterwards.
#include <gtest/gtest.h>

#include <random>

#include "emulator_test_bench.hpp"
#include "sim/flock_tracker_simulator.hpp"
#include "sim/serial_pipe.hpp"

namespace {

using sim_test::EmulatorBench;
using sim_test::kMs;

TEST(BadInputSurvival, RandomFramesAtThePuckEmulator) {
  EmulatorBench bench;
  bench.wake_all();
  std::mt19937 random(424242);
  for (int i = 0; i < 20000; ++i) {
    hal::CanFrame frame;
    frame.id = random() & 0x7FF;
    // Fully random: some land as valid commands (HI, RESET, moves), which the
    // emulator must obey without leaving its joint ranges.
    frame.dlc = static_cast<std::uint8_t>(random() % 9);
    for (auto& byte : frame.data) {
      byte = static_cast<std::uint8_t>(random());
    }
    bench.host().send(frame, bench.now);
    if (i % 16 == 0) {
      bench.run_for(kMs);
    }
  }
  bench.run_for(kMs);
  const auto& counters = bench.emulator.counters();
  EXPECT_EQ(counters.frames_received, 20001u);  // and the wake-up
  EXPECT_GT(counters.frames_ignored + counters.frames_malformed, 10000u);
  // Still a protocol-correct puck afterwards: wake it (random SETs may have
  // sent it to Monitor with RESET) and ask for STAT.
  bench.wake_all();
  const auto replies = bench.exchange(11, {5});
  ASSERT_EQ(replies.size(), 1u);
  EXPECT_EQ(replies[0].id, 0x566u);
  EXPECT_EQ(replies[0].dlc, 4);
  EXPECT_EQ(replies[0].data[0], 0x85);
  EXPECT_EQ(replies[0].data[2], 2);
  for (std::size_t i = 0; i < 4; ++i) {
    const double counts = bench.emulator.joint(i).motor_counts();
    EXPECT_GE(counts, 0.0);
    EXPECT_LE(counts, bench.emulator.joint(i).range_counts());
  }
}

class Origin final : public sim::WristTrajectory {
 public:
  sim::TrackerPose sensor_pose_at(hal::TimeNs) const noexcept override { return {}; }
};

TEST(BadInputSurvival, RandomCommandBytesAtTheTrackerSimulator) {
  sim::SerialPipe pipe(1 << 16);
  Origin origin;
  sim::FlockTrackerSimulator tracker(pipe.device_end(), origin, {});
  std::mt19937 random(99);
  std::uint8_t out[512];
  std::size_t n = 0;
  std::size_t written = 0;
  for (int step = 0; step < 2000; ++step) {
    std::uint8_t garbage[8];
    for (auto& byte : garbage) {
      byte = static_cast<std::uint8_t>(random());
    }
    pipe.host_end().write(garbage, written);
    tracker.step(step * kMs);
    while (pipe.host_end().read(out, n) == hal::Status::ok) {
    }
  }
  EXPECT_GT(tracker.counters().unknown_command_bytes, 1000u);
  // Still obeys: leave any half-read CHANGE VALUE with enough filler, then
  // ask for POSITION/ANGLES and one point.
  const std::uint8_t filler[4] = {'F', 'F', 'F', 'F'};
  pipe.host_end().write(filler, written);
  tracker.step(2001 * kMs);
  while (pipe.host_end().read(out, n) == hal::Status::ok) {
  }
  const std::uint8_t commands[2] = {'Y', 'B'};
  pipe.host_end().write(commands, written);
  tracker.step(2002 * kMs);
  ASSERT_EQ(pipe.host_end().read(out, n), hal::Status::ok);
  EXPECT_EQ(n, 12u);
  EXPECT_NE(out[0] & 0x80, 0);
}

}  // namespace
