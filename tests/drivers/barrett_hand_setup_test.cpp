// Configuration-time Barrett sequences against a scripted bus: the frames
// the host sends, byte for byte and with their timing on a stepped clock.
#include <gtest/gtest.h>

#include <array>
#include <map>
#include <string>

#include "drivers/barrett/frame_codec.hpp"
#include "drivers/barrett/hand_setup.hpp"
#include "fake_devices.hpp"
#include "test_support/test_time.hpp"

namespace barrett = drivers::barrett;

namespace {

using test_support::kMs;

// A minimal puck answerer for these tests: property values per node, and
// MODE going to 0 a given time after CMD=HI.
struct PuckScript {
  std::map<std::uint8_t, std::map<std::uint8_t, std::int32_t>> values;
  std::map<std::uint8_t, hal::TimeNs> hi_done_ns;
  hal::TimeNs hi_duration_ns = 2'000 * kMs;
  const hal::Clock* clock = nullptr;

  void install(test_fakes::ScriptedCanBus& bus) {
    bus.set_responder([this](const hal::CanFrame& sent, test_fakes::ScriptedCanBus& b) {
      const barrett::DecodedId id = barrett::decode_id(sent.id);
      if (id.to_group) {
        return;
      }
      const std::uint8_t node = id.to;
      if (!values.contains(node)) {
        return;  // nobody there
      }
      const std::uint8_t property = sent.data[0] & 0x7F;
      if ((sent.data[0] & 0x80) != 0) {
        const auto value = static_cast<std::int16_t>(sent.data[2] | (sent.data[3] << 8));
        values[node][property] = value;
        if (property == 29 && value == 13) {
          hi_done_ns[node] = clock->now_ns() + hi_duration_ns;
          values[node][8] = 5;  // moving
        }
        return;
      }
      if (property == 8 && hi_done_ns.contains(node) && clock->now_ns() >= hi_done_ns[node]) {
        values[node][8] = 0;
      }
      if (!values[node].contains(property)) {
        return;
      }
      const std::int32_t value = values[node][property];
      hal::CanFrame reply = barrett::encode_set(
          barrett::id_from_node_to_group(node, barrett::kGroupPropertyReply), property, value,
          property == 68 ? barrett::ValueWidth::bits32 : barrett::ValueWidth::bits16);
      b.reply(reply);
    });
  }
};

PuckScript awake_hand(const hal::Clock& clock) {
  PuckScript script;
  script.clock = &clock;
  for (std::uint8_t node = 11; node <= 14; ++node) {
    script.values[node] = {{0, 175}, {1, 5 | 0x0800}, {5, 2}, {8, 0}, {68, 4096}, {86, 20000}};
  }
  return script;
}

}  // namespace

TEST(BarrettHandSetup, WakeUpWritesStatTwoToEachPuckTenMillisecondsApartThenPolls) {
  test_fakes::SteppedClock clock;
  test_fakes::ScriptedCanBus bus(clock);
  PuckScript script = awake_hand(clock);
  script.install(bus);
  barrett::HandSetup setup(bus, clock);
  const hal::TimeNs start_ns = clock.now_ns();
  const std::array<std::uint8_t, 4> nodes{11, 12, 13, 14};
  ASSERT_EQ(setup.wake_up(nodes), hal::Status::ok);

  const auto& sent = bus.sent();
  ASSERT_EQ(sent.size(), 8u);
  for (std::size_t i = 0; i < 4; ++i) {
    EXPECT_EQ(sent[i].frame.id, nodes[i]);
    ASSERT_EQ(sent[i].frame.dlc, 4);
    EXPECT_EQ(sent[i].frame.data[0], 0x85);
    EXPECT_EQ(sent[i].frame.data[1], 0x00);
    EXPECT_EQ(sent[i].frame.data[2], 0x02);
    EXPECT_EQ(sent[i].frame.data[3], 0x00);
    EXPECT_EQ(sent[i].time_ns - start_ns, static_cast<hal::TimeNs>(i) * 10 * kMs);
  }
  for (std::size_t i = 4; i < 8; ++i) {
    EXPECT_EQ(sent[i].frame.id, nodes[i - 4]);
    ASSERT_EQ(sent[i].frame.dlc, 1);
    EXPECT_EQ(sent[i].frame.data[0], 0x05) << "GET STAT";
  }
  EXPECT_GE(sent[4].time_ns - sent[3].time_ns, 1000 * kMs) << "waits 1 s before polling";
}

TEST(BarrettHandSetup, WakeUpReportsAPuckThatDoesNotAnswer) {
  test_fakes::SteppedClock clock;
  test_fakes::ScriptedCanBus bus(clock);
  PuckScript script = awake_hand(clock);
  script.values.erase(13);
  script.install(bus);
  std::vector<std::pair<std::uint8_t, hal::Status>> reports;
  barrett::HandSetup setup(bus, clock, {}, [&reports](const barrett::SetupProgress& progress) {
    reports.emplace_back(progress.node, progress.status);
  });
  const std::array<std::uint8_t, 4> nodes{11, 12, 13, 14};
  EXPECT_EQ(setup.wake_up(nodes), hal::Status::timeout);
  bool saw_node_13_timeout = false;
  for (const auto& [node, status] : reports) {
    saw_node_13_timeout = saw_node_13_timeout || (node == 13 && status == hal::Status::timeout);
  }
  EXPECT_TRUE(saw_node_13_timeout);
}

TEST(BarrettHandSetup, BroadcastWakeSendsOneFrameToTheWholeBus) {
  test_fakes::SteppedClock clock;
  test_fakes::ScriptedCanBus bus(clock);
  PuckScript script = awake_hand(clock);
  script.install(bus);
  barrett::HandSetupConfig config;
  config.broadcast_wake = true;
  barrett::HandSetup setup(bus, clock, config);
  const std::array<std::uint8_t, 4> nodes{11, 12, 13, 14};
  ASSERT_EQ(setup.wake_up(nodes), hal::Status::ok);
  EXPECT_EQ(bus.sent()[0].frame.id, 0x400u);
  EXPECT_EQ(bus.sent()[0].frame.data[0], 0x85);
  EXPECT_EQ(bus.sent()[1].frame.data[0], 0x05);
}

TEST(BarrettHandSetup, EnumerationReadsStatVersRoleCtsIpnmOfEachAnsweringNode) {
  test_fakes::SteppedClock clock;
  test_fakes::ScriptedCanBus bus(clock);
  PuckScript script = awake_hand(clock);
  script.values[14][0] = 131;  // older spread firmware: HOLD moves to 94
  script.install(bus);
  barrett::HandSetup setup(bus, clock);
  std::vector<barrett::NodeInfo> found;
  ASSERT_EQ(setup.enumerate(found), hal::Status::ok);
  ASSERT_EQ(found.size(), 4u);
  EXPECT_EQ(found[0].node, 11);
  EXPECT_EQ(found[0].vers, 175);
  EXPECT_TRUE(found[0].is_bhand());
  EXPECT_TRUE(found[0].has_strain_gauge());
  EXPECT_FALSE(found[0].has_tactile());
  EXPECT_EQ(found[0].cts, 4096);
  EXPECT_EQ(found[0].ipnm, 20000);
  EXPECT_EQ(setup.table_for(14).id(barrett::Property::hold), 94);
  EXPECT_EQ(setup.table_for(11).id(barrett::Property::hold), 77);
  // 31 GET STAT probes (IDs 1..31) plus 4 reads for each of 4 nodes.
  std::size_t stat_probes = 0;
  for (const auto& sent : bus.sent()) {
    stat_probes += sent.frame.dlc == 1 && sent.frame.data[0] == 5 ? 1 : 0;
  }
  EXPECT_EQ(stat_probes, 31u);
  EXPECT_EQ(bus.sent().size(), 31u + 16u);
}

TEST(BarrettHandSetup, IncompleteHandIsNamed) {
  std::vector<barrett::NodeInfo> found(3);
  for (std::uint8_t i = 0; i < 3; ++i) {
    found[i] = barrett::NodeInfo{static_cast<std::uint8_t>(11 + i), 2, 175, 5, 4096, 20000};
  }
  std::string problem;
  EXPECT_FALSE(barrett::HandSetup::hand_complete(found, problem));
  EXPECT_NE(problem.find("node 14 missing"), std::string::npos) << problem;
  found.push_back(barrett::NodeInfo{14, 2, 175, 9, 4096, 20000});
  EXPECT_FALSE(barrett::HandSetup::hand_complete(found, problem));
  EXPECT_NE(problem.find("node 14 has ROLE 9"), std::string::npos) << problem;
  found[3].role = 5;
  EXPECT_TRUE(barrett::HandSetup::hand_complete(found, problem)) << problem;
}

TEST(BarrettHandSetup, HiInitialisesFingersFirstThenTheSpread) {
  test_fakes::SteppedClock clock;
  test_fakes::ScriptedCanBus bus(clock);
  PuckScript script = awake_hand(clock);
  script.install(bus);
  barrett::HandSetup setup(bus, clock);
  std::vector<barrett::NodeInfo> found;
  std::string problem;
  ASSERT_EQ(setup.bring_up(found, problem), hal::Status::ok) << problem;
  bus.clear_sent();
  ASSERT_EQ(setup.initialise_hand(), hal::Status::ok);

  const auto& sent = bus.sent();
  // First three frames: CMD=HI (9D 00 0D 00) to 11, 12, 13.
  for (std::size_t i = 0; i < 3; ++i) {
    EXPECT_EQ(sent[i].frame.id, 11u + i);
    ASSERT_EQ(sent[i].frame.dlc, 4);
    EXPECT_EQ(sent[i].frame.data[0], 0x9D);
    EXPECT_EQ(sent[i].frame.data[2], 0x0D);
  }
  // The spread gets CMD=HI only after the fingers' MODE reads 0.
  std::size_t spread_hi = 0;
  for (std::size_t i = 0; i < sent.size(); ++i) {
    if (sent[i].frame.id == 14 && sent[i].frame.data[0] == 0x9D) {
      spread_hi = i;
    }
  }
  ASSERT_GT(spread_hi, 3u);
  EXPECT_GE(sent[spread_hi].time_ns - sent[0].time_ns, script.hi_duration_ns);
  EXPECT_EQ(sent[spread_hi - 1].frame.id, 13u);
  EXPECT_EQ(sent[spread_hi - 1].frame.data[0], 0x08) << "last MODE poll of F3";
}

TEST(BarrettHandSetup, HiNeedsTheFirmwareTableBeforeItCanWriteCmd) {
  test_fakes::SteppedClock clock;
  test_fakes::ScriptedCanBus bus(clock);
  barrett::HandSetup setup(bus, clock);
  EXPECT_EQ(setup.initialise_hand(), hal::Status::not_supported);
  EXPECT_TRUE(bus.sent().empty());
}

TEST(BarrettHandSetup, HiTimesOutWhenAFingerNeverStops) {
  test_fakes::SteppedClock clock;
  test_fakes::ScriptedCanBus bus(clock);
  PuckScript script = awake_hand(clock);
  script.hi_duration_ns = 60'000 * kMs;
  script.install(bus);
  barrett::HandSetup setup(bus, clock);
  std::vector<barrett::NodeInfo> found;
  std::string problem;
  ASSERT_EQ(setup.bring_up(found, problem), hal::Status::ok) << problem;
  bus.clear_sent();
  const hal::TimeNs start_ns = clock.now_ns();
  EXPECT_EQ(setup.initialise_hand(), hal::Status::timeout);
  const hal::TimeNs elapsed_ns = clock.now_ns() - start_ns;
  EXPECT_GE(elapsed_ns, 6'000 * kMs);
  EXPECT_LT(elapsed_ns, 6'500 * kMs);
  for (const auto& sent : bus.sent()) {
    EXPECT_FALSE(sent.frame.id == 14 && sent.frame.data[0] == 0x9D) << "spread not started";
  }
}

TEST(BarrettHandSetup, GetReturnsTheValueAndIgnoresOtherNodesReplies) {
  test_fakes::SteppedClock clock;
  test_fakes::ScriptedCanBus bus(clock);
  PuckScript script = awake_hand(clock);
  script.install(bus);
  // A stray reply from node 12 arrives before node 11's answer.
  bus.reply(barrett::encode_set(0x586, 5, 7, barrett::ValueWidth::bits16), 50'000);
  barrett::HandSetup setup(bus, clock);
  std::int32_t value = 0;
  ASSERT_EQ(setup.get(11, barrett::Property::stat, value), hal::Status::ok);
  EXPECT_EQ(value, 2);
  EXPECT_EQ(setup.get(20, barrett::Property::stat, value), hal::Status::timeout);
  EXPECT_EQ(setup.set(11, barrett::Property::mode, 3), hal::Status::not_supported)
      << "MODE is unknown in the Monitor table until VERS is read";
}
