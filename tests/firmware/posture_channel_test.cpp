// The posture channels' processing in the RT loop (firmware/posture_channel.hpp):
// validation, staleness, smoothing and slew, the mapping onto eigengrasps.
#include "firmware/posture_channel.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "doubles.hpp"
#include "test_support/allocation_counter.hpp"

namespace {

constexpr hal::TimeNs kCycle_ns = 2'000'000;  // 500 Hz

firmware::PostureChannelConfig one_channel_on_spread() {
  firmware::PostureChannelConfig config;
  config.enabled = true;
  config.channel_count = 1;
  config.channels[0].eigengrasp = 0;
  config.channels[0].amplitude_at_0 = -1.0;
  config.channels[0].amplitude_at_1 = 1.0;
  config.smoothing_time_constant_s = 0.0;  // no smoothing unless a test asks
  config.max_rate_per_s = 0.0;             // no slew limit unless a test asks
  return config;
}

hal::PostureChannelReading reading_of(double value, hal::TimeNs time_ns) {
  hal::PostureChannelReading reading;
  reading.values[0] = value;
  reading.fresh_mask = 1;
  reading.time_ns = time_ns;
  return reading;
}

}  // namespace

TEST(PostureChannel, MapsTheValueLinearlyOntoItsEigengrasp) {
  firmware::PostureChannelProcessor processor(one_channel_on_spread(),
                                              firmware_test::barrett_like_basis());
  EXPECT_FALSE(processor.wish().any()) << "no reading yet: no wish";
  const hal::PostureChannelReading reading = reading_of(0.75, 1000);
  processor.update(&reading, false, 1000);
  const planner::online::PostureWish& wish = processor.wish();
  ASSERT_TRUE(wish.wishes(0));
  EXPECT_FALSE(wish.wishes(1));
  EXPECT_NEAR(wish.amplitudes[0], 0.5, 1e-12);  // -1 + 0.75 * 2
  EXPECT_NEAR(wish.scales[0], 2.0, 1e-12);
  EXPECT_DOUBLE_EQ(wish.weight, one_channel_on_spread().planner_weight);
}

TEST(PostureChannel, UnsetEndsOfTheMappingAreTheEigengraspsRange) {
  firmware::PostureChannelConfig config = one_channel_on_spread();
  config.channels[0].eigengrasp = 1;
  config.channels[0].amplitude_at_0 = std::numeric_limits<double>::quiet_NaN();
  config.channels[0].amplitude_at_1 = std::numeric_limits<double>::quiet_NaN();
  firmware::PostureChannelProcessor processor(config, firmware_test::barrett_like_basis());
  const hal::PostureChannelReading at_one = reading_of(1.0, 0);
  processor.update(&at_one, false, 0);
  EXPECT_NEAR(processor.wish().amplitudes[1], 2.86, 1e-12);
  EXPECT_NEAR(processor.wish().scales[1], 2.86 + 1.37, 1e-12);
}

TEST(PostureChannel, IgnoresNaNAndClampsOutOfRangeCountingBoth) {
  firmware::PostureChannelProcessor processor(one_channel_on_spread(),
                                              firmware_test::barrett_like_basis());
  hal::TimeNs now_ns = 0;
  const hal::PostureChannelReading good = reading_of(0.5, now_ns);
  processor.update(&good, false, now_ns);
  now_ns += kCycle_ns;
  const hal::PostureChannelReading nan = reading_of(std::nan(""), now_ns);
  processor.update(&nan, false, now_ns);
  EXPECT_NEAR(processor.wish().amplitudes[0], 0.0, 1e-12) << "NaN leaves the last valid value";
  now_ns += kCycle_ns;
  const hal::PostureChannelReading huge = reading_of(7.0, now_ns);
  processor.update(&huge, false, now_ns);
  EXPECT_NEAR(processor.wish().amplitudes[0], 1.0, 1e-12) << "clamped to 1";
  now_ns += kCycle_ns;
  const hal::PostureChannelReading negative_infinity =
      reading_of(-std::numeric_limits<double>::infinity(), now_ns);
  processor.update(&negative_infinity, false, now_ns);
  EXPECT_EQ(processor.counters().readings, 4u);
  EXPECT_EQ(processor.counters().invalid_values, 2u);
  EXPECT_EQ(processor.counters().clamped_values, 1u);
}

TEST(PostureChannel, AChannelSilentBeyondTheStaleTimeWishesNothingUntilItIsBack) {
  firmware::PostureChannelConfig config = one_channel_on_spread();
  config.stale_after_s = 0.100;
  firmware::PostureChannelProcessor processor(config, firmware_test::barrett_like_basis());
  const hal::PostureChannelReading first = reading_of(0.2, 0);
  processor.update(&first, false, 0);
  ASSERT_TRUE(processor.wish().any());
  // 100 ms of nothing: still live; just past it: dead, counted once.
  processor.update(nullptr, false, 100'000'000);
  EXPECT_TRUE(processor.wish().any());
  processor.update(nullptr, true, 100'000'001);
  EXPECT_FALSE(processor.wish().any());
  processor.update(nullptr, true, 300'000'000);
  EXPECT_EQ(processor.counters().stale_losses, 1u);
  EXPECT_EQ(processor.counters().device_errors, 2u);
  // Only NaN coming: still dead.
  const hal::PostureChannelReading nan = reading_of(std::nan(""), 302'000'000);
  processor.update(&nan, false, 302'000'000);
  EXPECT_FALSE(processor.wish().any());
  // Back: the new value at once, not smoothed up from the old one.
  firmware::PostureChannelConfig smoothed = config;
  smoothed.smoothing_time_constant_s = 1.0;
  firmware::PostureChannelProcessor slow(smoothed, firmware_test::barrett_like_basis());
  slow.update(&first, false, 0);
  slow.update(nullptr, false, 200'000'000);
  const hal::PostureChannelReading back = reading_of(0.9, 210'000'000);
  slow.update(&back, false, 210'000'000);
  EXPECT_NEAR(slow.channel_value(0), 0.9, 1e-12);
}

TEST(PostureChannel, SlewLimitsASteppedChannel) {
  firmware::PostureChannelConfig config = one_channel_on_spread();
  config.max_rate_per_s = 2.0;
  firmware::PostureChannelProcessor processor(config, firmware_test::barrett_like_basis());
  hal::TimeNs now_ns = 0;
  const hal::PostureChannelReading zero = reading_of(0.0, now_ns);
  processor.update(&zero, false, now_ns);
  double previous = processor.channel_value(0);
  double largest_step = 0.0;
  int cycles_to_one = -1;
  for (int cycle = 1; cycle <= 400; ++cycle) {
    now_ns += kCycle_ns;
    const hal::PostureChannelReading one = reading_of(1.0, now_ns);
    processor.update(&one, false, now_ns);
    largest_step = std::max(largest_step, processor.channel_value(0) - previous);
    previous = processor.channel_value(0);
    if (cycles_to_one < 0 && previous >= 1.0 - 1e-9) {
      cycles_to_one = cycle;
    }
  }
  EXPECT_LE(largest_step, 2.0 * 0.002 + 1e-12);
  EXPECT_NEAR(cycles_to_one, 250, 1) << "0 to 1 at 2 per second: 0.5 s of 2 ms cycles";
}

TEST(PostureChannel, SmoothingQuietsANoisyChannel) {
  firmware::PostureChannelConfig config = one_channel_on_spread();
  config.smoothing_time_constant_s = 0.05;
  config.max_rate_per_s = 2.0;
  firmware::PostureChannelProcessor processor(config, firmware_test::barrett_like_basis());
  std::mt19937_64 random(5);
  std::normal_distribution<double> noise(0.0, 0.05);
  double sum_squares_in = 0.0;
  double sum_squares_out = 0.0;
  int counted = 0;
  for (int cycle = 0; cycle < 5000; ++cycle) {
    const hal::TimeNs now_ns = cycle * kCycle_ns;
    // 100 Hz readings, as an EMG adapter's.
    if (cycle % 5 == 0) {
      const double raw = 0.5 + noise(random);
      const hal::PostureChannelReading reading = reading_of(raw, now_ns);
      processor.update(&reading, false, now_ns);
      if (cycle > 500) {
        sum_squares_in += (raw - 0.5) * (raw - 0.5);
        sum_squares_out += (processor.channel_value(0) - 0.5) * (processor.channel_value(0) - 0.5);
        ++counted;
      }
    } else {
      processor.update(nullptr, false, now_ns);
    }
  }
  const double rms_in = std::sqrt(sum_squares_in / counted);
  const double rms_out = std::sqrt(sum_squares_out / counted);
  EXPECT_LT(rms_out, 0.5 * rms_in) << "in " << rms_in << ", out " << rms_out;
  // The estimate sees the raw noise (each reading's step from the smoothed
  // value), within a fifth of it.
  EXPECT_NEAR(processor.wish().noise, 0.05, 0.01);
}

TEST(PostureChannel, AnEigengraspTheHandLacksWishesNothing) {
  firmware::PostureChannelConfig config = one_channel_on_spread();
  config.channels[0].eigengrasp = 5;
  firmware::PostureChannelProcessor processor(config, firmware_test::barrett_like_basis());
  const hal::PostureChannelReading reading = reading_of(0.5, 0);
  processor.update(&reading, false, 0);
  EXPECT_FALSE(processor.wish().any());
  firmware::PostureChannelProcessor no_basis(one_channel_on_spread(), {});
  no_basis.update(&reading, false, 0);
  EXPECT_FALSE(no_basis.wish().any()) << "a planner without eigengrasps: no wish";
}

TEST(PostureChannel, UpdatingAllocatesNothing) {
  firmware::PostureChannelProcessor processor(one_channel_on_spread(),
                                              firmware_test::barrett_like_basis());
  test_support::AllocationScope scope;
  for (int cycle = 0; cycle < 100; ++cycle) {
    const hal::PostureChannelReading reading = reading_of(0.01 * cycle, cycle * kCycle_ns);
    processor.update(cycle % 3 == 0 ? nullptr : &reading, false, cycle * kCycle_ns);
  }
  EXPECT_EQ(scope.allocations(), 0u);
}
