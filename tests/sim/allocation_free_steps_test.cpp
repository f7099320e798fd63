// Simulated devices stepped in lockstep allocate nothing per step (DESIGN.md
// §5): a whole wake-up, HI, streamed position and tracker stream session.
#include <gtest/gtest.h>

#include "can_frames.hpp"
#include "emulator_test_bench.hpp"
#include "sim/flock_tracker_simulator.hpp"
#include "sim/serial_pipe.hpp"
#include "sim/simulated_clock.hpp"
#include "test_support/allocation_counter.hpp"

namespace {

class StillWrist final : public sim::WristTrajectory {
 public:
  sim::TrackerPose sensor_pose_at(hal::TimeNs time_ns) const noexcept override {
    sim::TrackerPose pose;
    pose.position_m = {0.1 + static_cast<double>(time_ns) * 1e-11, 0.0, 0.2};
    return pose;
  }
};

class GraspedObject final : public sim::FingerContactHook {
 public:
  sim::FingerContact finger_contact(std::size_t,
                                    const sim::FingerLinkAngles& angles) noexcept override {
    sim::FingerContact contact;
    contact.inner_link_held = angles.inner_rad > 0.8;
    contact.fingertip_held = angles.fingertip_rad > 0.7;
    return contact;
  }
};

using sim_test::frame;

TEST(AllocationFreeSteps, EmulatorTrackerBusAndClockAllocateNothingPerStep) {
  // Everything is built before the scope opens, as after arming.
  sim::SimulatedClock clock;
  sim::VirtualCanBus bus(2, 256);
  sim::BarrettHandEmulator emulator(bus.endpoint(1), {});
  GraspedObject object;
  emulator.set_contact_hook(&object);
  sim::SerialPipe pipe(4096);
  StillWrist wrist;
  sim::FlockTrackerConfig tracker_config;
  tracker_config.position_noise_m = 0.001;
  tracker_config.byte_drop_probability = 0.01;
  sim::FlockTrackerSimulator tracker(pipe.device_end(), wrist, tracker_config);
  hal::CanBus& host = bus.endpoint(0);
  const std::uint8_t stream = '@';
  std::size_t written = 0;
  std::uint8_t bytes[256];
  hal::CanFrame received;
  std::uint64_t replies = 0;
  std::uint64_t tracker_bytes = 0;

  test_support::AllocationScope scope;
  pipe.host_end().write({&stream, 1}, written);
  for (int cycle = 0; cycle < 5000; ++cycle) {  // 5 s at 1 kHz
    const hal::TimeNs now = clock.now_ns();
    if (cycle == 0) {
      host.send(frame(0x400, {0x85, 0x00, 0x02, 0x00}), now);
    } else if (cycle == 10) {
      host.send(frame(0x405, {0x9D, 0x00, 13, 0x00}), now);  // HI on every puck
    } else if (cycle == 1500) {
      host.send(frame(0x405, {0x88, 0x00, 3, 0x00}), now);                 // PID
      host.send(frame(0x405, {0xB0, 0x00, 0x40, 0x0D, 0x03, 0x00}), now);  // P = 200000
    } else if (cycle > 1500) {
      host.send(frame(0x405, {48}), now);  // GET P: packed position stream
    }
    emulator.step(now);
    tracker.step(now);
    while (host.receive(received) == hal::Status::ok) {
      ++replies;
    }
    std::size_t n = 0;
    while (pipe.host_end().read(bytes, n) == hal::Status::ok) {
      tracker_bytes += n;
    }
    clock.sleep_until_ns(now + 1'000'000);
    clock.advance_to_ns(clock.requested_deadline_ns());
  }
  EXPECT_EQ(scope.allocations(), 0u);
  EXPECT_GE(replies, 4u * 3499u) << "every GET P was answered by four pucks";
  EXPECT_GT(tracker_bytes, 400u * 12u);
  EXPECT_TRUE(emulator.joint(0).broken_away()) << "the contact hook ran during the steps";
}

}  // namespace
