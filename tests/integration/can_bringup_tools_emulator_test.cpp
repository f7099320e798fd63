// The bring-up tools `handctl can-probe` and `handctl hand` (their whole
// logic, command line to exit code) against the Barrett puck emulator on an
// in-process bus, in lockstep: the normal paths, a missing puck, a dead bus
// and bad arguments, without a kernel CAN socket.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <initializer_list>
#include <string>
#include <string_view>
#include <vector>

#include "drivers/barrett/conversions.hpp"
#include "firmware/can_bringup_tools.hpp"
#include "sim/barrett_hand_emulator.hpp"
#include "sim/barrett_puck_protocol.hpp"
#include "sim/device_stepping_clock.hpp"
#include "sim/simulated_clock.hpp"
#include "sim/stepped_device.hpp"
#include "sim/virtual_can_bus.hpp"
#include "test_support/captured_stream.hpp"

namespace {

// The emulator's own protocol table (written apart from drivers/barrett, so
// the expectations do not restate what the tools under test use).
namespace puck = sim::barrett;
constexpr std::uint8_t kPropCmd = puck::prop::CMD;
constexpr std::uint8_t kPropMode = puck::prop::MODE;
constexpr std::uint8_t kPropE = puck::prop::E;
constexpr std::uint8_t kPropP = puck::prop::P;
constexpr std::int32_t kCmdHi = puck::cmd::HI;
constexpr std::int32_t kCmdClose = puck::cmd::C;
constexpr std::int32_t kCmdOpen = puck::cmd::O;
constexpr auto kModeTrapezoidal = static_cast<std::int32_t>(puck::Mode::trapezoidal);
// Host (node 0) to the hand group.
constexpr std::uint32_t kHandGroupId = puck::kGroupFlag | puck::kGroupHand;

// Every frame on the bus, host's and pucks', in order.
class FrameRecorder final : public sim::SteppedDevice {
 public:
  explicit FrameRecorder(hal::CanBus& bus) : bus_(bus) { frames_.reserve(1 << 18); }

  void step(hal::TimeNs /*now_ns*/) noexcept override {
    hal::CanFrame frame;
    while (bus_.receive(frame) == hal::Status::ok) {
      frames_.push_back(frame);
    }
  }

  // True when the host sent SET property = value to this ID (node or group).
  bool saw_set(std::uint32_t id, std::uint8_t property, std::int32_t value) const {
    for (const hal::CanFrame& frame : frames_) {
      if (frame.id != id || frame.dlc < 4 || frame.data[0] != (0x80 | property)) {
        continue;
      }
      std::uint32_t bits = 0;
      for (std::size_t i = 2; i < frame.dlc; ++i) {
        bits |= static_cast<std::uint32_t>(frame.data[i]) << (8 * (i - 2));
      }
      if (static_cast<std::int32_t>(bits) == value) {
        return true;
      }
    }
    return false;
  }
  std::size_t size() const { return frames_.size(); }

 private:
  hal::CanBus& bus_;
  std::vector<hal::CanFrame> frames_;
};

using test_support::CapturedStream;

struct ToolResult {
  int exit_code = -1;
  std::string out;
  std::string err;
};

using Tool = int (*)(std::span<const std::string_view>, hal::Clock&, const firmware::CanBusOpener&,
                     firmware::ToolOutput);

// Host on endpoint 0, the emulator on 1, the recorder on 2.
struct ToolRig {
  ToolRig() : emulator(bus.endpoint(1), {}), recorder(bus.endpoint(2)) {
    clock.add_device(emulator);
    clock.add_device(recorder);
  }

  hal::CanBus& host() { return bus.endpoint(0); }

  ToolResult run(Tool tool, std::initializer_list<std::string_view> arguments) {
    const firmware::CanBusOpener open_bus = [this](std::string_view spec, std::string& error) {
      opened.emplace_back(spec);
      if (spec != "sim0") {
        error = "interface '" + std::string(spec) + "' does not exist";
        return static_cast<hal::CanBus*>(nullptr);
      }
      return &host();
    };
    CapturedStream out;
    CapturedStream err;
    ToolResult result;
    result.exit_code =
        tool({arguments.begin(), arguments.size()}, clock, open_bus, {out.stream(), err.stream()});
    result.out = out.text();
    result.err = err.text();
    return result;
  }
  ToolResult probe(std::initializer_list<std::string_view> arguments) {
    return run(firmware::can_probe_tool, arguments);
  }
  ToolResult hand(std::initializer_list<std::string_view> arguments) {
    return run(firmware::hand_tool, arguments);
  }

  sim::SimulatedClock time;
  sim::DeviceSteppingClock clock{time};
  sim::VirtualCanBus bus{3};
  sim::BarrettHandEmulator emulator;
  FrameRecorder recorder;
  std::vector<std::string> opened;  // every spec the tool asked to open
};

bool contains(const std::string& text, std::string_view part) {
  return text.find(part) != std::string::npos;
}

// ---- can-probe ----

TEST(CanProbeTool, ListsEveryHandPuckAndExitsZeroForACompleteHand) {
  ToolRig rig;
  const ToolResult result = rig.probe({"--can", "sim0"});
  EXPECT_EQ(result.exit_code, 0) << result.out << result.err;
  EXPECT_EQ(rig.opened, std::vector<std::string>{"sim0"});
  EXPECT_TRUE(result.out.starts_with("node  name          role     vers   cts    stat"))
      << result.out;
  EXPECT_TRUE(contains(result.out, "11    F1            0x0805   175    4096   2 READY"))
      << result.out;
  EXPECT_TRUE(contains(result.out, "12    F2            0x0805   175    4096   2 READY"));
  EXPECT_TRUE(contains(result.out, "13    F3            0x0805   175    4096   2 READY"));
  EXPECT_TRUE(contains(result.out, "14    spread        0x0005   175    4096   2 READY"));
  EXPECT_TRUE(contains(result.out, "BHAND strain-gauge"));
  EXPECT_TRUE(contains(result.out, "hand complete: F1, F2, F3 and spread answer (VERS 175)"));
  EXPECT_TRUE(result.err.empty()) << result.err;
}

TEST(CanProbeTool, VerboseReportsEveryBringUpStepOnStderr) {
  ToolRig rig;
  const ToolResult result = rig.probe({"--can", "sim0", "--verbose"});
  EXPECT_EQ(result.exit_code, 0);
  EXPECT_TRUE(contains(result.err, "role-check node 0: hand complete (ok)")) << result.err;
}

TEST(CanProbeTool, SilentPuckMakesTheHandIncompleteAndIsNamed) {
  ToolRig rig;
  rig.emulator.set_puck_silent(1, true);
  const ToolResult result = rig.probe({"--can", "sim0"});
  EXPECT_EQ(result.exit_code, 1);
  EXPECT_TRUE(contains(result.out, "11    F1")) << result.out;
  EXPECT_FALSE(contains(result.out, "12    F2")) << result.out;
  EXPECT_TRUE(contains(result.out, "13    F3"));
  EXPECT_TRUE(contains(result.out, "14    spread"));
  EXPECT_TRUE(contains(result.out, "hand incomplete: node 12 missing")) << result.out;
}

TEST(CanProbeTool, DifferingFirmwareVersionIsListedAndMakesTheHandIncomplete) {
  ToolRig rig;
  rig.emulator.set_firmware_version(2, 160);
  const ToolResult result = rig.probe({"--can", "sim0"});
  EXPECT_EQ(result.exit_code, 1);
  EXPECT_TRUE(contains(result.out, "13    F3            0x0805   160")) << result.out;
  EXPECT_TRUE(contains(result.out, "hand incomplete: node 13 VERS 160 differs from F1's 175"))
      << result.out;
}

TEST(CanProbeTool, DeadBusListsNoPuckAndExitsOne) {
  ToolRig rig;
  rig.emulator.set_bus_off(true);
  const ToolResult result = rig.probe({"--can", "sim0"});
  EXPECT_EQ(result.exit_code, 1);
  EXPECT_TRUE(contains(result.out,
                       "hand incomplete: node 11 missing; node 12 missing; "
                       "node 13 missing; node 14 missing"))
      << result.out;
}

TEST(CanProbeTool, HostControllerBusOffIsReportedAndExitsOne) {
  ToolRig rig;
  rig.bus.endpoint(0).inject_state(hal::CanBusState::bus_off);
  const ToolResult result = rig.probe({"--can", "sim0"});
  EXPECT_EQ(result.exit_code, 1);
  EXPECT_TRUE(contains(result.out, "bus_off_events 1")) << result.out;
  EXPECT_TRUE(contains(result.out, "hand incomplete: node 11 missing"));
  EXPECT_EQ(rig.recorder.size(), 0u) << "nothing reached the bus";
}

TEST(CanProbeTool, InterfaceThatCannotBeOpenedIsNamedAndExitsOne) {
  ToolRig rig;
  const ToolResult result = rig.probe({"--can", "can7"});
  EXPECT_EQ(result.exit_code, 1);
  EXPECT_EQ(result.err, "handctl can-probe: interface 'can7' does not exist\n");
  EXPECT_TRUE(result.out.empty());
}

TEST(CanProbeTool, BadCommandLineExitsTwoNamingTheArgumentBeforeOpeningTheBus) {
  ToolRig rig;
  ToolResult result = rig.probe({"--can", "sim0", "extra"});
  EXPECT_EQ(result.exit_code, 2);
  EXPECT_TRUE(result.err.starts_with("handctl can-probe: unexpected argument 'extra'\nusage:"))
      << result.err;
  result = rig.probe({});
  EXPECT_EQ(result.exit_code, 2);
  EXPECT_TRUE(result.err.starts_with("handctl can-probe: --can is required\n"));
  result = rig.probe({"--can", "sim0", "--fast"});
  EXPECT_EQ(result.exit_code, 2);
  EXPECT_TRUE(contains(result.err, "unknown option '--fast'")) << result.err;
  EXPECT_TRUE(rig.opened.empty());
  EXPECT_EQ(rig.recorder.size(), 0u);
}

TEST(CanProbeTool, HelpGoesToStdoutAndExitsZero) {
  ToolRig rig;
  const ToolResult result = rig.probe({"--help"});
  EXPECT_EQ(result.exit_code, 0);
  EXPECT_TRUE(result.out.starts_with("usage: handctl can-probe --can IFACE")) << result.out;
  EXPECT_TRUE(rig.opened.empty());
}

// ---- hand ----

TEST(HandTool, InitSendsHiToEveryPuckAndHomesThem) {
  ToolRig rig;
  const ToolResult result = rig.hand({"--can", "sim0", "init"});
  EXPECT_EQ(result.exit_code, 0) << result.err;
  EXPECT_EQ(result.out, "hand init: ok\n");
  for (std::uint8_t node = 11; node <= 14; ++node) {
    EXPECT_TRUE(rig.recorder.saw_set(node, kPropCmd, kCmdHi)) << "node " << int{node};
    const std::size_t index = node - 11u;
    EXPECT_FALSE(rig.emulator.hi_in_progress(index));
    EXPECT_EQ(rig.emulator.property(index, kPropP), 0) << "homed at the open stop";
    EXPECT_DOUBLE_EQ(rig.emulator.joint(index).motor_counts(), 0.0);
  }
}

TEST(HandTool, CloseThenOpenMovesTheFingersToCtAndBackToOt) {
  ToolRig rig;
  ASSERT_EQ(rig.hand({"--can", "sim0", "init"}).exit_code, 0);
  ToolResult result = rig.hand({"--can", "sim0", "close"});
  EXPECT_EQ(result.exit_code, 0) << result.err;
  EXPECT_EQ(result.out, "hand close: ok\n");
  EXPECT_TRUE(rig.recorder.saw_set(kHandGroupId, kPropCmd, kCmdClose));
  for (std::size_t finger = 0; finger < 3; ++finger) {
    EXPECT_NEAR(rig.emulator.joint(finger).motor_counts(), 195000.0, 200.0) << finger;
    EXPECT_GT(rig.emulator.finger_angles(finger).inner_rad, 2.0);
  }
  // The spread is not checked: CMD=C goes to group 5, which holds the spread
  // too, and close_hand() waits for the fingers only (an open question, see
  // HandSetup::close_hand).

  result = rig.hand({"--can", "sim0", "open"});
  EXPECT_EQ(result.exit_code, 0) << result.err;
  EXPECT_EQ(result.out, "hand open: ok\n");
  EXPECT_TRUE(rig.recorder.saw_set(kHandGroupId, kPropCmd, kCmdOpen));
  for (std::size_t finger = 0; finger < 3; ++finger) {
    EXPECT_NEAR(rig.emulator.joint(finger).motor_counts(), 0.0, 200.0) << finger;
    EXPECT_NEAR(rig.emulator.finger_angles(finger).inner_rad, 0.0, 3e-3);
  }
}

TEST(HandTool, MoveReachesTheGivenJointAnglesAndLeavesTheOthers) {
  ToolRig rig;
  ASSERT_EQ(rig.hand({"--can", "sim0", "init"}).exit_code, 0);
  const ToolResult result = rig.hand({"--can", "sim0", "move", "f1=1.0,f3=0.5,spread=0.8"});
  EXPECT_EQ(result.exit_code, 0) << result.err;
  EXPECT_EQ(result.out, "hand move: ok\n");
  const drivers::barrett::JointConversion conversion{};
  EXPECT_TRUE(rig.recorder.saw_set(
      11, kPropE, drivers::barrett::finger_counts_from_inner_rad(1.0, conversion)));
  EXPECT_TRUE(
      rig.recorder.saw_set(14, kPropE, drivers::barrett::spread_counts_from_rad(0.8, conversion)));
  EXPECT_TRUE(rig.recorder.saw_set(11, kPropMode, kModeTrapezoidal));
  EXPECT_FALSE(rig.recorder.saw_set(12, kPropMode, kModeTrapezoidal)) << "F2 not asked to move";
  EXPECT_NEAR(rig.emulator.finger_angles(0).inner_rad, 1.0, 1e-3);
  EXPECT_NEAR(rig.emulator.finger_angles(1).inner_rad, 0.0, 1e-9);
  EXPECT_NEAR(rig.emulator.finger_angles(2).inner_rad, 0.5, 1e-3);
  EXPECT_NEAR(rig.emulator.spread_angle_rad(), 0.8, 1e-3);
}

TEST(HandTool, SilentPuckStopsTheToolBeforeAnyCommandAndIsNamed) {
  ToolRig rig;
  rig.emulator.set_puck_silent(3, true);
  const ToolResult result = rig.hand({"--can", "sim0", "close"});
  EXPECT_EQ(result.exit_code, 1);
  EXPECT_TRUE(contains(result.err, "handctl hand: hand incomplete: node 14 missing")) << result.err;
  EXPECT_TRUE(result.out.empty()) << result.out;
  EXPECT_FALSE(rig.recorder.saw_set(kHandGroupId, kPropCmd, kCmdClose));
}

TEST(HandTool, DeadBusIsAClearErrorAndExitsOne) {
  ToolRig rig;
  rig.emulator.set_bus_off(true);
  const ToolResult result = rig.hand({"--can", "sim0", "init"});
  EXPECT_EQ(result.exit_code, 1);
  EXPECT_TRUE(contains(result.err,
                       "handctl hand: hand incomplete: node 11 missing; node 12 "
                       "missing; node 13 missing; node 14 missing"))
      << result.err;
  EXPECT_FALSE(rig.recorder.saw_set(11, kPropCmd, kCmdHi));
}

TEST(HandTool, HostControllerBusOffIsAClearErrorAndExitsOne) {
  ToolRig rig;
  rig.bus.endpoint(0).inject_state(hal::CanBusState::bus_off);
  const ToolResult result = rig.hand({"--can", "sim0", "open"});
  EXPECT_EQ(result.exit_code, 1);
  EXPECT_TRUE(contains(result.err, "(bus_off)")) << result.err;
  EXPECT_TRUE(contains(result.err, "hand incomplete")) << result.err;
  EXPECT_EQ(rig.recorder.size(), 0u);
}

TEST(HandTool, InterfaceThatCannotBeOpenedIsNamedAndExitsOne) {
  ToolRig rig;
  const ToolResult result = rig.hand({"--can", "can7", "init"});
  EXPECT_EQ(result.exit_code, 1);
  EXPECT_EQ(result.err, "handctl hand: interface 'can7' does not exist\n");
}

struct BadArguments {
  std::vector<std::string_view> arguments;
  std::string_view message;
};

class HandToolBadArguments : public testing::TestWithParam<BadArguments> {};

TEST_P(HandToolBadArguments, ExitTwoNamingTheArgumentWithoutTouchingTheBus) {
  ToolRig rig;
  const std::vector<std::string_view>& arguments = GetParam().arguments;
  CapturedStream out;
  CapturedStream err;
  const int exit_code = firmware::hand_tool(arguments, rig.clock,
                                            [&rig](std::string_view spec, std::string&) {
                                              rig.opened.emplace_back(spec);
                                              return &rig.host();
                                            },
                                            {out.stream(), err.stream()});
  EXPECT_EQ(exit_code, 2);
  const std::string text = err.text();
  EXPECT_TRUE(text.starts_with("handctl hand: " + std::string(GetParam().message) + "\nusage:"))
      << text;
  EXPECT_TRUE(out.text().empty());
  EXPECT_TRUE(rig.opened.empty());
  EXPECT_EQ(rig.recorder.size(), 0u);
}

INSTANTIATE_TEST_SUITE_P(
    CommandLines, HandToolBadArguments,
    testing::Values(
        BadArguments{{"init"}, "--can is required"},
        BadArguments{{"--can", "sim0"}, "ACTION is required"},
        BadArguments{{"--can", "sim0", "wave"},
                     "ACTION: must be init, open, close or move, not 'wave'"},
        BadArguments{{"--can", "sim0", "--fast", "init"}, "unknown option '--fast'"},
        BadArguments{{"--can"},
                     "--can: 1 required IFACE|cannelloni:REMOTE_PORT[:LOCAL_PORT] missing"},
        BadArguments{{"--can", "sim0", "init", "now"}, "unexpected argument 'now'"},
        BadArguments{{"--can", "sim0", "move"}, "move takes one argument DOF=rad,..."},
        BadArguments{{"--can", "sim0", "move", "f1"}, "move: 'f1' is not DOF=rad"},
        BadArguments{{"--can", "sim0", "move", "f4=1"},
                     "move: unknown DOF 'f4' (f1, f2, f3, spread)"},
        BadArguments{{"--can", "sim0", "move", "f1=abc"},
                     "option 'move f1': 'abc' is not a finite number"},
        BadArguments{{"--can", "sim0", "move", "f1=3"},
                     "move: f1=3.000000 is outside 0..2.443461 rad"},
        BadArguments{{"--can", "sim0", "move", "spread=-0.1"},
                     "move: spread=-0.100000 is outside 0..3.141593 rad"},
        BadArguments{{"--can", "sim0", "move", "f1=1,f1=2"}, "move: DOF 'f1' given twice"}));

}  // namespace
