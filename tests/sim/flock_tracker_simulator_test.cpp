// The tracker simulator's byte stream decodes back to the trajectory, obeys
// the Flock commands, and its faults are deterministic from the seed.
#include "sim/flock_tracker_simulator.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <numbers>
#include <vector>

#include "flock_test_decoder.hpp"
#include "sim/serial_pipe.hpp"
#include "test_support/test_time.hpp"

namespace {

using sim::FlockRecordFormat;
using sim::FlockTrackerConfig;
using sim::FlockTrackerSimulator;
using Bytes = std::vector<std::uint8_t>;

using test_support::kMs;
constexpr double kDeg = std::numbers::pi / 180.0;

// Fixed pose, or a slow line along x (1 m/s) when moving.
class TestTrajectory final : public sim::WristTrajectory {
 public:
  sim::TrackerPose sensor_pose_at(hal::TimeNs time_ns) const noexcept override {
    sim::TrackerPose pose;
    pose.position_m = {0.30, -0.20, 0.10};
    if (moving) {
      pose.position_m[0] = static_cast<double>(time_ns) * 1e-9;
    }
    pose.rotation = sim::rotation_from_zyx_angles({30 * kDeg, -20 * kDeg, 10 * kDeg});
    return pose;
  }
  bool moving = false;
};

struct Rig {
  explicit Rig(const FlockTrackerConfig& config = {}) : tracker(pipe.device_end(), path, config) {}

  void command(std::initializer_list<std::uint8_t> bytes) {
    const Bytes data(bytes);
    std::size_t written = 0;
    pipe.host_end().write(data, written);
  }

  Bytes run_for(hal::TimeNs duration) {
    Bytes out;
    const hal::TimeNs end = now + duration;
    while (now < end) {
      tracker.step(now);
      std::uint8_t buffer[256];
      std::size_t n = 0;
      while (pipe.host_end().read(buffer, n) == hal::Status::ok) {
        out.insert(out.end(), buffer, buffer + n);
      }
      now += kMs;
    }
    return out;
  }

  sim::SerialPipe pipe{1 << 16};
  TestTrajectory path;
  FlockTrackerSimulator tracker;
  hal::TimeNs now = 0;
};

TEST(FlockRecordEncoder, PositionAnglesRoundTripsWithinQuantisation) {
  TestTrajectory path;
  std::uint8_t bytes[24];
  ASSERT_EQ(sim::encode_flock_record(FlockRecordFormat::position_angles, path.sensor_pose_at(0),
                                     36.0, bytes),
            12u);
  const auto record = sim_test::decode_flock_record({bytes, 12}, 36.0);
  const double position_step_in = 36.0 * 4 / 32768.0;  // 14 significant bits
  EXPECT_NEAR(record.position_in[0], 0.30 / 0.0254, position_step_in);
  EXPECT_NEAR(record.position_in[1], -0.20 / 0.0254, position_step_in);
  EXPECT_NEAR(record.position_in[2], 0.10 / 0.0254, position_step_in);
  const double angle_step_deg = 180.0 * 4 / 32768.0;
  EXPECT_NEAR(record.zyx_deg[0], 30.0, angle_step_deg);
  EXPECT_NEAR(record.zyx_deg[1], -20.0, angle_step_deg);
  EXPECT_NEAR(record.zyx_deg[2], 10.0, angle_step_deg);
}

TEST(FlockRecordEncoder, PhasingBitIsOnTheFirstByteOnly) {
  TestTrajectory path;
  for (auto format : {FlockRecordFormat::position_angles, FlockRecordFormat::position_matrix}) {
    std::uint8_t bytes[24];
    const std::size_t size = sim::encode_flock_record(format, path.sensor_pose_at(0), 36.0, bytes);
    EXPECT_NE(bytes[0] & 0x80, 0);
    for (std::size_t i = 1; i < size; ++i) {
      EXPECT_EQ(bytes[i] & 0x80, 0) << "byte " << i;
    }
  }
}

TEST(FlockRecordEncoder, MatrixWordsAreTheRotationRowByRow) {
  TestTrajectory path;
  const sim::TrackerPose pose = path.sensor_pose_at(0);
  std::uint8_t bytes[24];
  ASSERT_EQ(sim::encode_flock_record(FlockRecordFormat::position_matrix, pose, 72.0, bytes), 24u);
  const auto record = sim_test::decode_flock_record({bytes, 24}, 72.0);
  for (std::size_t i = 0; i < 9; ++i) {
    EXPECT_NEAR(record.matrix[i], pose.rotation[i], 4.0 / 32768.0) << "element " << i;
  }
  EXPECT_NEAR(record.position_in[0], 0.30 / 0.0254, 72.0 * 4 / 32768.0);
}

TEST(FlockRecordEncoder, PositionsBeyondTheRangeSaturateAndAnglesWrap) {
  EXPECT_EQ(sim::flock_position_word(2.0, 36.0), 32767);
  EXPECT_EQ(sim::flock_position_word(-2.0, 36.0), -32768);
  EXPECT_EQ(sim::flock_angle_word(std::numbers::pi), -32768);
  EXPECT_EQ(sim::flock_angle_word(-std::numbers::pi / 2), -16384);
}

TEST(FlockTrackerSimulator, PointSendsOneRecord) {
  Rig rig;
  rig.command({'B'});
  const Bytes out = rig.run_for(5 * kMs);
  ASSERT_EQ(out.size(), 12u);
  EXPECT_NE(out[0] & 0x80, 0);
}

TEST(FlockTrackerSimulator, StreamRunsAtTheRecordRateUntilPoint) {
  Rig rig;
  rig.command({'@'});
  Bytes out = rig.run_for(1000 * kMs);
  EXPECT_EQ(out.size(), 100u * 12u);  // 100 Hz
  rig.command({'B'});
  out = rig.run_for(500 * kMs);
  EXPECT_EQ(out.size(), 12u) << "POINT ends stream mode after its one record";
}

TEST(FlockTrackerSimulator, RecordFormatCommandsSwitchTheRecordSize) {
  Rig rig;
  rig.command({'Z', 'B'});
  EXPECT_EQ(rig.run_for(2 * kMs).size(), 24u);
  rig.command({'Y', 'B'});
  EXPECT_EQ(rig.run_for(2 * kMs).size(), 12u);
}

TEST(FlockTrackerSimulator, ChangeValueOfPositionScalingSelects72Inches) {
  Rig rig;
  rig.command({'P', 3, 1, 0, 'B'});
  const Bytes out = rig.run_for(2 * kMs);
  EXPECT_EQ(rig.tracker.range_in(), 72.0);
  ASSERT_EQ(out.size(), 12u);
  const auto record = sim_test::decode_flock_record(out, 72.0);
  EXPECT_NEAR(record.position_in[0], 0.30 / 0.0254, 72.0 * 4 / 32768.0);
  rig.command({'O', 3});
  EXPECT_EQ(rig.run_for(2 * kMs), (Bytes{1, 0}));
}

TEST(FlockTrackerSimulator, ExtendedRangeTransmitterScalesBy144Inches) {
  FlockTrackerConfig config;
  config.extended_range_transmitter = true;
  Rig rig(config);
  rig.command({'B'});
  const auto record = sim_test::decode_flock_record(rig.run_for(2 * kMs), 144.0);
  EXPECT_NEAR(record.position_in[1], -0.20 / 0.0254, 144.0 * 4 / 32768.0);
}

TEST(FlockTrackerSimulator, MeasurementRateParameterChangesTheStreamPeriod) {
  Rig rig;
  rig.command({'P', 7, 0x00, 0x32, '@'});  // 50 Hz × 256 = 0x3200
  EXPECT_EQ(rig.run_for(1000 * kMs).size(), 50u * 12u);
}

TEST(FlockTrackerSimulator, LatencyShowsThePoseFromEarlier) {
  FlockTrackerConfig config;
  config.latency_ns = 50 * kMs;
  Rig rig(config);
  rig.path.moving = true;
  rig.run_for(500 * kMs);
  rig.command({'B'});
  const Bytes out = rig.run_for(kMs);
  const auto record = sim_test::decode_flock_record(out, 36.0);
  EXPECT_NEAR(record.position_in[0] * 0.0254, 0.500 - 0.050, 0.0002);
}

TEST(FlockTrackerSimulator, SilenceWindowSendsNothing) {
  FlockTrackerConfig config;
  config.silences.push_back({200 * kMs, 400 * kMs});
  Rig rig(config);
  rig.command({'@'});
  EXPECT_EQ(rig.run_for(200 * kMs).size(), 20u * 12u);
  EXPECT_TRUE(rig.run_for(200 * kMs).empty());
  EXPECT_EQ(rig.run_for(200 * kMs).size(), 20u * 12u);
  EXPECT_EQ(rig.tracker.counters().records_silenced, 20u);
}

TEST(FlockTrackerSimulator, UnknownCommandBytesAreCountedAndSurvived) {
  Rig rig;
  rig.command({0x01, 'x', 0xF1, 'B'});
  EXPECT_EQ(rig.run_for(2 * kMs).size(), 12u);
  EXPECT_EQ(rig.tracker.counters().unknown_command_bytes, 2u);
}

Bytes faulty_stream(std::uint64_t seed) {
  FlockTrackerConfig config;
  config.seed = seed;
  config.position_noise_m = 0.002;
  config.angle_noise_rad = 0.01;
  config.byte_drop_probability = 0.05;
  Rig rig(config);
  rig.command({'@'});
  return rig.run_for(2000 * kMs);
}

TEST(FlockTrackerSimulator, NoiseAndDropsAreDeterministicFromTheSeed) {
  const Bytes first = faulty_stream(7);
  EXPECT_EQ(first, faulty_stream(7));
  EXPECT_NE(first, faulty_stream(8));
  // About 5 % of 200 records × 12 bytes dropped.
  const double dropped = 2400.0 - static_cast<double>(first.size());
  EXPECT_NEAR(dropped / 2400.0, 0.05, 0.02);
}

TEST(FlockTrackerSimulator, DriftMovesTheMeasuredPositionAtTheConfiguredSpeed) {
  FlockTrackerConfig config;
  config.drift_m_per_s = 0.005;
  Rig rig(config);
  rig.command({'@'});
  const Bytes out = rig.run_for(10000 * kMs);
  ASSERT_EQ(out.size(), 1000u * 12u);
  auto position_m = [&](std::size_t index) {
    const auto record = sim_test::decode_flock_record({out.data() + 12 * index, 12}, 36.0);
    return std::array<double, 3>{record.position_in[0] * 0.0254, record.position_in[1] * 0.0254,
                                 record.position_in[2] * 0.0254};
  };
  const std::array<double, 3> first = position_m(0);
  const std::array<double, 3> last = position_m(999);
  const double moved_m = std::hypot(last[0] - first[0], last[1] - first[1], last[2] - first[2]);
  // 9.99 s at 5 mm/s, to within the records' quantisation (0.11 mm per axis).
  EXPECT_NEAR(moved_m, 0.005 * 9.99, 3e-4);
  EXPECT_NEAR(first[0], 0.30, 2e-4);
}

TEST(FlockTrackerSimulator, DropoutsRemoveWholeRecordsAtTheConfiguredRate) {
  FlockTrackerConfig config;
  config.dropout_rate_hz = 2.0;
  config.max_dropout_s = 0.2;
  Rig rig(config);
  rig.command({'@'});
  const Bytes out = rig.run_for(60000 * kMs);
  ASSERT_EQ(out.size() % 12, 0u);  // whole records only
  const std::uint64_t dropped = rig.tracker.counters().records_dropped_out;
  EXPECT_EQ(dropped + out.size() / 12, 6000u);
  // 2 dropouts a second of 0.1 s on average (uniform up to 0.2 s): about a
  // fifth of the records, fewer as a dropout cannot start inside another.
  EXPECT_GT(dropped, 600u);
  EXPECT_LT(dropped, 1500u);
  // The same seed gives the same stream.
  Rig again(config);
  again.command({'@'});
  EXPECT_EQ(again.run_for(60000 * kMs), out);
}

TEST(FlockTrackerSimulator, NoiseHasTheConfiguredSpread) {
  FlockTrackerConfig config;
  config.position_noise_m = 0.002;
  Rig rig(config);
  rig.command({'@'});
  const Bytes out = rig.run_for(10000 * kMs);
  ASSERT_EQ(out.size(), 1000u * 12u);
  double sum = 0.0, sum_squares = 0.0;
  for (std::size_t i = 0; i < 1000; ++i) {
    const auto record = sim_test::decode_flock_record({out.data() + 12 * i, 12}, 36.0);
    const double error_m = record.position_in[0] * 0.0254 - 0.30;
    sum += error_m;
    sum_squares += error_m * error_m;
  }
  const double mean = sum / 1000.0;
  const double sigma = std::sqrt(sum_squares / 1000.0 - mean * mean);
  EXPECT_NEAR(mean, 0.0, 0.0003);
  EXPECT_NEAR(sigma, 0.002, 0.0002);
}

}  // namespace

namespace {

TEST(FlockTrackerSimulator, RtsResetSilencesTheUnitAndRestoresItsDefaults) {
  FlockTrackerConfig config;
  config.streaming_at_power_up = true;
  Rig rig(config);
  rig.tracker.follow_rts_of(rig.pipe.device_end());
  rig.command({'Z'});
  EXPECT_EQ(rig.run_for(100 * kMs).size(), 10u * 24u);
  rig.pipe.host_end().set_modem_lines(true, false);
  EXPECT_TRUE(rig.run_for(1000 * kMs).empty());
  rig.pipe.host_end().set_modem_lines(false, false);
  rig.command({'@'});  // ignored while the unit boots (1 s)
  EXPECT_TRUE(rig.run_for(1500 * kMs).empty());
  rig.command({'@'});
  EXPECT_EQ(rig.run_for(100 * kMs).size(), 10u * 12u) << "POSITION/ANGLES again after reset";
  EXPECT_EQ(rig.tracker.counters().resets, 1u);
}

}  // namespace
