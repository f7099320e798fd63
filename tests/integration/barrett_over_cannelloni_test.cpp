// The real Barrett driver and the puck emulator on two cannelloni UDP
// endpoints on 127.0.0.1, as a firmware process and a simulator process
// would run without kernel CAN. Stepped in lockstep on one thread; loopback
// UDP delivers a datagram before sendto() returns on Linux, which the test
// relies on (and would show as timeouts if it did not hold).
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "drivers/barrett/hand_link.hpp"
#include "drivers/barrett/hand_setup.hpp"
#include "drivers/linux/cannelloni_udp_can_bus.hpp"
#include "sim/barrett_hand_emulator.hpp"
#include "sim/device_stepping_clock.hpp"
#include "sim/simulated_clock.hpp"
#include "test_support/test_time.hpp"

namespace {

namespace barrett = drivers::barrett;
using test_support::kMs;

TEST(BarrettOverCannelloni, WakeUpHiAndPositionStreamingOverLoopbackUdp) {
  drivers::CannelloniUdpCanBus firmware_side;
  drivers::CannelloniUdpCanBus simulator_side;
  drivers::CannelloniUdpConfig config;
  ASSERT_EQ(firmware_side.open(config), hal::Status::ok) << firmware_side.error_message();
  ASSERT_EQ(simulator_side.open(config), hal::Status::ok) << simulator_side.error_message();
  firmware_side.set_remote_port(simulator_side.local_port());
  simulator_side.set_remote_port(firmware_side.local_port());

  sim::SimulatedClock time;
  sim::DeviceSteppingClock clock(time);
  sim::BarrettHandEmulator emulator(simulator_side, {});
  clock.add_device(emulator);

  barrett::HandSetup setup(firmware_side, clock);
  std::vector<barrett::NodeInfo> found;
  std::string problem;
  ASSERT_EQ(setup.bring_up(found, problem), hal::Status::ok) << problem;
  ASSERT_EQ(setup.initialise_hand(), hal::Status::ok);

  barrett::HandLink link(firmware_side, clock, setup.hand_table(), {});
  ASSERT_EQ(link.send_group_mode(barrett::Mode::pid), hal::Status::ok);
  for (int i = 0; i < 1500; ++i) {
    link.send_joint_targets({{0.7, 0.7, 0.7}, 0.5});
    link.request_positions();
    clock.sleep_until_ns(clock.now_ns() + kMs);
    link.poll();
  }
  EXPECT_FALSE(link.check_faults().any());
  EXPECT_NEAR(link.joint_state().fingers[2].inner_rad, 0.7, 2e-5);
  EXPECT_NEAR(link.joint_state().spread_rad, 0.5, 2e-4);
  EXPECT_EQ(firmware_side.transport_counters().malformed_datagrams, 0u);
  EXPECT_EQ(simulator_side.transport_counters().malformed_datagrams, 0u);
  EXPECT_EQ(firmware_side.transport_counters().sequence_gaps, 0u);
  EXPECT_EQ(emulator.counters().frames_malformed, 0u);
}

}  // namespace
