// The real Barrett driver (drivers/barrett) against the puck emulator over the
// in-process bus, in lockstep: two independent implementations of the same
// protocol facts check each other.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "drivers/barrett/conversions.hpp"
#include "drivers/barrett/hand_link.hpp"
#include "drivers/barrett/hand_setup.hpp"
#include "sim/barrett_hand_emulator.hpp"
#include "sim/device_stepping_clock.hpp"
#include "sim/simulated_clock.hpp"
#include "sim/virtual_can_bus.hpp"
#include "test_support/test_time.hpp"

namespace {

namespace barrett = drivers::barrett;
using test_support::kMs;

struct HandRig {
  explicit HandRig(const sim::BarrettEmulatorConfig& config = {})
      : emulator(bus.endpoint(1), config) {
    clock.add_device(emulator);
  }

  hal::CanBus& host() { return bus.endpoint(0); }

  // Wake-up, enumeration, role check and HI, as handctl does at start-up.
  void bring_up_and_home() {
    barrett::HandSetup setup(host(), clock, {}, [this](const barrett::SetupProgress& p) {
      progress.push_back(std::string(barrett::to_string(p.step)) + " " + std::to_string(p.node) +
                         " " + std::string(hal::to_string(p.status)));
    });
    std::vector<barrett::NodeInfo> found;
    std::string problem;
    ASSERT_EQ(setup.bring_up(found, problem), hal::Status::ok) << problem;
    nodes = found;
    ASSERT_EQ(setup.initialise_hand(), hal::Status::ok);
    // Streaming needs TSTOP = 0 (devices.md): otherwise a finger blocked by
    // an object leaves PID after TSTOP, and the next streamed SET P, written
    // outside PID, redefines its encoder.
    ASSERT_EQ(setup.set_group(barrett::kGroupHand, barrett::Property::tstop, 0), hal::Status::ok);
    table = setup.hand_table();
  }

  // One RT cycle: request feedback, let a millisecond pass, read it.
  void cycle(barrett::HandLink& link) {
    link.request_positions();
    clock.sleep_until_ns(clock.now_ns() + kMs);
    link.poll();
  }

  sim::SimulatedClock time;
  sim::DeviceSteppingClock clock{time};
  sim::VirtualCanBus bus{2};
  sim::BarrettHandEmulator emulator;
  barrett::PropertyTable table;
  std::vector<barrett::NodeInfo> nodes;
  std::vector<std::string> progress;
};

TEST(BarrettDriverAgainstEmulator, WakeUpEnumeratesTheFourHandPucks) {
  HandRig rig;
  rig.bring_up_and_home();
  std::string problem;
  EXPECT_TRUE(barrett::HandSetup::hand_complete(rig.nodes, problem)) << problem;
  std::size_t hand_pucks = 0;
  for (const auto& node : rig.nodes) {
    if (node.node >= 11 && node.node <= 14) {
      ++hand_pucks;
      EXPECT_EQ(node.stat, 2);
      EXPECT_EQ(node.vers, 175);
      EXPECT_TRUE(node.is_bhand());
      EXPECT_EQ(node.cts, 4096);
      EXPECT_EQ(node.ipnm, 20000);
      EXPECT_EQ(node.has_strain_gauge(), node.node != 14);
    }
  }
  EXPECT_EQ(hand_pucks, 4u);
  EXPECT_EQ(rig.nodes.size(), 4u) << "no other node may answer";
}

TEST(BarrettDriverAgainstEmulator, HiHomesEveryPuckWithinItsTimeout) {
  HandRig rig;
  const hal::TimeNs start = rig.clock.now_ns();
  rig.bring_up_and_home();
  for (std::size_t i = 0; i < 4; ++i) {
    EXPECT_FALSE(rig.emulator.hi_in_progress(i));
    EXPECT_EQ(rig.emulator.property(i, 48), 0) << "P zeroed at the open stop, puck " << i;
    EXPECT_DOUBLE_EQ(rig.emulator.joint(i).motor_counts(), 0.0);
  }
  EXPECT_EQ(rig.emulator.property(3, 8), 3) << "the spread holds (HOLD = 1)";
  // 1 s wake settle + about 0.45 s fingers + 0.4 s spread, polled at 50 ms.
  const double seconds = static_cast<double>(rig.clock.now_ns() - start) * 1e-9;
  EXPECT_GT(seconds, 1.8);
  EXPECT_LT(seconds, 3.0);
}

TEST(BarrettDriverAgainstEmulator, StreamedPositionTargetsAreReachedAndFedBack) {
  HandRig rig;
  rig.bring_up_and_home();
  barrett::HandLinkConfig config;
  barrett::HandLink link(rig.host(), rig.clock, rig.table, config);
  ASSERT_EQ(link.send_group_mode(barrett::Mode::pid), hal::Status::ok);
  const barrett::HandJointTargets targets{{0.4, 0.8, 1.2}, 1.0};
  for (int i = 0; i < 2000; ++i) {
    ASSERT_EQ(link.send_joint_targets(targets), hal::Status::ok);
    rig.cycle(link);
    EXPECT_FALSE(link.check_faults().any()) << "cycle " << i;
  }
  const barrett::HandJointState state = link.joint_state();
  for (std::size_t f = 0; f < 3; ++f) {
    const auto puck = static_cast<barrett::Puck>(f);
    EXPECT_EQ(link.feedback(puck).motor_counts, rig.emulator.property(f, 48));
    EXPECT_NEAR(state.fingers[f].inner_rad, targets.finger_inner_rad[f], 2e-5);
    EXPECT_NEAR(state.fingers[f].inner_rad, rig.emulator.finger_angles(f).inner_rad, 2e-5);
    EXPECT_NEAR(state.fingers[f].fingertip_rad, rig.emulator.finger_angles(f).fingertip_rad, 1e-4);
    EXPECT_FALSE(state.fingers[f].broken_away);
  }
  EXPECT_NEAR(state.spread_rad, 1.0, 2e-4);
  EXPECT_NEAR(state.spread_rad, rig.emulator.spread_angle_rad(), 2e-4);
  EXPECT_EQ(link.counters().unexpected_frames, 0u);
  EXPECT_GE(link.counters().position_replies, 4u * 1999u);
}

class InnerLinkContact final : public sim::FingerContactHook {
 public:
  sim::FingerContact finger_contact(std::size_t finger,
                                    const sim::FingerLinkAngles& angles) noexcept override {
    sim::FingerContact contact;
    contact.inner_link_held = finger == 0 && angles.inner_rad >= 0.5;
    return contact;
  }
};

TEST(BarrettDriverAgainstEmulator, DriverSeesTheBreakawayThroughTheJointEncoder) {
  HandRig rig;
  InnerLinkContact contact;
  rig.emulator.set_contact_hook(&contact);
  rig.bring_up_and_home();
  barrett::HandLink link(rig.host(), rig.clock, rig.table, {});
  link.send_group_mode(barrett::Mode::pid);
  const barrett::HandJointTargets targets{{1.2, 1.2, 1.2}, 0.0};
  for (int i = 0; i < 3000; ++i) {
    link.send_joint_targets(targets);
    rig.cycle(link);
  }
  const barrett::HandJointState state = link.joint_state();
  ASSERT_TRUE(rig.emulator.joint(0).broken_away());
  EXPECT_TRUE(state.fingers[0].broken_away);
  EXPECT_NEAR(state.fingers[0].inner_rad, rig.emulator.finger_angles(0).inner_rad, 1e-4);
  EXPECT_NEAR(state.fingers[0].fingertip_rad, rig.emulator.finger_angles(0).fingertip_rad, 1e-4);
  EXPECT_FALSE(state.fingers[1].broken_away);
  EXPECT_NEAR(state.fingers[1].inner_rad, 1.2, 2e-5);
}

TEST(BarrettDriverAgainstEmulator, Bh8280FeedbackHasNoJointEncoder) {
  sim::BarrettEmulatorConfig config;
  config.model = sim::BarrettHandModel::bh8_280;
  HandRig rig(config);
  rig.bring_up_and_home();
  barrett::HandLink link(rig.host(), rig.clock, rig.table, {});
  link.send_group_mode(barrett::Mode::pid);
  for (int i = 0; i < 1500; ++i) {
    link.send_joint_targets({{0.9, 0.0, 0.0}, 0.0});
    rig.cycle(link);
  }
  EXPECT_FALSE(link.feedback(barrett::Puck::f1).joint_counts.has_value());
  const barrett::FingerAngles f1 = link.joint_state().fingers[0];
  EXPECT_NEAR(f1.inner_rad, 0.9, 2e-5);
  EXPECT_NEAR(f1.fingertip_rad, 0.3, 1e-5);
}

TEST(BarrettDriverAgainstEmulator, PackedTorqueSlotsAgreeForTheBHandApiOrder) {
  sim::BarrettEmulatorConfig emulator_config;
  emulator_config.pidx = {3, 4, 1, 2};
  HandRig rig(emulator_config);
  rig.bring_up_and_home();
  barrett::HandLinkConfig config;
  config.pidx = {3, 4, 1, 2};
  barrett::HandLink link(rig.host(), rig.clock, rig.table, config);
  const std::array<double, 4> joint_nm{0.5, -0.25, 1.0, -0.1};
  ASSERT_EQ(link.send_joint_torques(joint_nm), hal::Status::ok);
  rig.clock.sleep_until_ns(rig.clock.now_ns() + kMs);
  for (std::size_t i = 0; i < 4; ++i) {
    const double ratio =
        i == 3 ? config.conversion.spread_ratio : config.conversion.finger_inner_ratio;
    EXPECT_EQ(rig.emulator.property(i, 42),
              barrett::puck_torque_from_joint_nm(joint_nm[i], ratio, config.conversion))
        << "puck " << i;
  }
}

TEST(BarrettDriverAgainstEmulator, SilentPuckIsReportedOverdue) {
  HandRig rig;
  rig.bring_up_and_home();
  barrett::HandLink link(rig.host(), rig.clock, rig.table, {});
  for (int i = 0; i < 20; ++i) {
    rig.cycle(link);
  }
  EXPECT_FALSE(link.check_faults().any());
  rig.emulator.set_puck_silent(1, true);
  bool overdue = false;
  for (int i = 0; i < 30 && !overdue; ++i) {
    rig.cycle(link);
    overdue = link.check_faults().reply_overdue[1];
  }
  EXPECT_TRUE(overdue);
  EXPECT_FALSE(link.check_faults().reply_overdue[0]);
}

TEST(BarrettDriverAgainstEmulator, BringUpFailsCleanlyWhenAPuckIsSilent) {
  HandRig rig;
  rig.emulator.set_puck_silent(2, true);
  barrett::HandSetup setup(rig.host(), rig.clock);
  std::vector<barrett::NodeInfo> found;
  std::string problem;
  EXPECT_NE(setup.bring_up(found, problem), hal::Status::ok);
  EXPECT_FALSE(problem.empty());
}

TEST(BarrettDriverAgainstEmulator, HostBusOffIsReportedAsAFault) {
  HandRig rig;
  rig.bring_up_and_home();
  barrett::HandLink link(rig.host(), rig.clock, rig.table, {});
  rig.bus.endpoint(0).inject_state(hal::CanBusState::bus_off);
  rig.cycle(link);
  EXPECT_TRUE(link.check_faults().bus_off);
}

}  // namespace
