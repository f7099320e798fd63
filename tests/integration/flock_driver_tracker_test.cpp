// The real Flock of Birds driver (drivers/flock) against the tracker
// simulator over the in-process serial pipe, in lockstep, clean and with
// noise and dropped bytes.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "drivers/flock/flock_tracker.hpp"
#include "sim/device_stepping_clock.hpp"
#include "sim/flock_tracker_simulator.hpp"
#include "sim/serial_pipe.hpp"
#include "sim/simulated_clock.hpp"
#include "test_support/test_time.hpp"

namespace {

using test_support::kMs;

// A wrist sweeping a circle while turning, in the tracker frame.
class CircleSweep final : public sim::WristTrajectory {
 public:
  sim::TrackerPose sensor_pose_at(hal::TimeNs time_ns) const noexcept override {
    const double t = static_cast<double>(time_ns) * 1e-9;
    sim::TrackerPose pose;
    pose.position_m = {0.3 * std::cos(t), 0.3 * std::sin(t), 0.1};
    pose.rotation = sim::rotation_from_zyx_angles({0.5 * std::sin(t), 0.3, -0.4});
    return pose;
  }
};

struct TrackerRig {
  explicit TrackerRig(const sim::FlockTrackerConfig& config)
      : simulator(pipe.device_end(), path, config) {
    simulator.follow_rts_of(pipe.device_end());
    clock.add_device(simulator);
  }

  sim::SimulatedClock time;
  sim::DeviceSteppingClock clock{time};
  sim::SerialPipe pipe{8192};
  CircleSweep path;
  sim::FlockTrackerSimulator simulator;
};

struct Comparison {
  std::size_t records = 0;
  double worst_position_error_m = 0.0;
  double worst_rotation_error = 0.0;
};

// Runs the driver for the duration at 1 kHz and compares every pose it
// produces with the trajectory at the time the record was sent.
Comparison run_and_compare(TrackerRig& rig, drivers::flock::FlockTracker& tracker,
                           hal::TimeNs duration) {
  Comparison result;
  const hal::TimeNs end = rig.clock.now_ns() + duration;
  while (rig.clock.now_ns() < end) {
    rig.clock.sleep_until_ns(rig.clock.now_ns() + kMs);
    // Polled every millisecond, a 100 Hz stream completes at most one record
    // per poll, so the newest sample is every sample.
    hal::WristSample sample;
    if (tracker.poll(sample) != hal::Status::ok) {
      continue;
    }
    // The simulator emits a record in the device step at the end of a sleep
    // and the driver reads it at that same simulated time.
    const sim::TrackerPose truth = rig.path.sensor_pose_at(sample.time_ns);
    for (std::size_t a = 0; a < 3; ++a) {
      result.worst_position_error_m = std::max(
          result.worst_position_error_m, std::abs(sample.position_m[a] - truth.position_m[a]));
    }
    for (std::size_t e = 0; e < 9; ++e) {
      result.worst_rotation_error =
          std::max(result.worst_rotation_error, std::abs(sample.rotation[e] - truth.rotation[e]));
    }
    ++result.records;
  }
  return result;
}

TEST(FlockDriverAgainstTracker, StartUpStreamsPositionAnglesThatMatchTheTrajectory) {
  sim::FlockTrackerConfig unit;
  unit.streaming_at_power_up = true;  // the RTS reset must stop this first
  unit.format = sim::FlockRecordFormat::position_matrix;
  TrackerRig rig(unit);
  drivers::flock::FlockTracker tracker(rig.pipe.host_end(), rig.clock, {});
  ASSERT_EQ(tracker.start(), hal::Status::ok);
  const Comparison result = run_and_compare(rig, tracker, 2000 * kMs);
  EXPECT_TRUE(rig.simulator.streaming());
  EXPECT_EQ(rig.simulator.counters().resets, 1u);
  EXPECT_EQ(rig.simulator.format(), sim::FlockRecordFormat::position_angles);
  EXPECT_GE(result.records, 199u);
  // 14-bit words: 36 in / 8192 = 0.11 mm; angles pi / 8192 rad.
  EXPECT_LT(result.worst_position_error_m, 36.0 * 0.0254 / 8192.0);
  EXPECT_LT(result.worst_rotation_error, 3.0 * std::numbers::pi / 8192.0);
  EXPECT_EQ(tracker.counters().parser.resyncs, 0u);
  EXPECT_EQ(tracker.counters().parser.bytes_dropped, 0u);
}

TEST(FlockDriverAgainstTracker, SeventyTwoInchRangeIsConfiguredAndScaled) {
  TrackerRig rig({});
  drivers::flock::TrackerConfig config;
  config.conversion.range_in = 72.0;
  drivers::flock::FlockTracker tracker(rig.pipe.host_end(), rig.clock, config);
  ASSERT_EQ(tracker.start(), hal::Status::ok);
  const Comparison result = run_and_compare(rig, tracker, 500 * kMs);
  EXPECT_EQ(rig.simulator.range_in(), 72.0);
  EXPECT_GE(result.records, 49u);
  EXPECT_LT(result.worst_position_error_m, 72.0 * 0.0254 / 8192.0);
}

TEST(FlockDriverAgainstTracker, PositionMatrixAgreesWhenMatrixWordsAreRowsOfTheRotation) {
  TrackerRig rig({});
  drivers::flock::TrackerConfig config;
  config.format = drivers::flock::RecordFormat::position_matrix;
  // The simulator sends R_TrackerSensor row by row (the Flock manual's M =
  // R^T column by column); the driver's default reads the words the other way.
  config.conversion.matrix_words_column_major = false;
  drivers::flock::FlockTracker tracker(rig.pipe.host_end(), rig.clock, config);
  ASSERT_EQ(tracker.start(), hal::Status::ok);
  const Comparison result = run_and_compare(rig, tracker, 1000 * kMs);
  EXPECT_EQ(rig.simulator.format(), sim::FlockRecordFormat::position_matrix);
  EXPECT_GE(result.records, 99u);
  EXPECT_LT(result.worst_rotation_error, 2.0 / 8192.0);
}

TEST(FlockDriverAgainstTracker, NoisyStreamWithDroppedBytesResynchronisesAndStaysWithinNoise) {
  sim::FlockTrackerConfig config;
  config.seed = 2008;
  config.position_noise_m = 0.001;
  config.angle_noise_rad = 0.002;
  config.byte_drop_probability = 0.01;
  config.silences.push_back({4000 * kMs, 4500 * kMs});
  TrackerRig rig(config);
  drivers::flock::FlockTracker tracker(rig.pipe.host_end(), rig.clock, {});
  ASSERT_EQ(tracker.start(), hal::Status::ok);
  const Comparison result = run_and_compare(rig, tracker, 10000 * kMs);
  const auto& sent = rig.simulator.counters();
  const auto& parser = tracker.counters().parser;
  EXPECT_GT(sent.bytes_dropped, 0u);
  EXPECT_GT(parser.resyncs, 0u);
  // A record that lost a byte is never delivered; the rest all are (about
  // 11 % of records lose a byte at 1 % per byte).
  EXPECT_LE(result.records, sent.records_sent);
  EXPECT_GE(result.records, static_cast<std::size_t>(0.8 * static_cast<double>(sent.records_sent)));
  EXPECT_EQ(sent.records_silenced, 50u);
  // 6 sigma plus quantisation: a corrupted record would be far off.
  EXPECT_LT(result.worst_position_error_m, 6 * 0.001 + 36.0 * 0.0254 / 8192.0);
  EXPECT_LT(result.worst_rotation_error, 6 * 0.004 + 3.0 * std::numbers::pi / 8192.0);
}

}  // namespace
