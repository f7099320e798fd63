// The evdev posture-channel backend fed through a pipe as the kernel would
// feed it: struct input_event records (linux/input.h).
#include "drivers/linux/evdev_posture_channel.hpp"

#include <gtest/gtest.h>
#include <linux/input.h>
#include <unistd.h>

#include <array>
#include <cmath>
#include <string_view>

#include "fake_devices.hpp"
#include "test_pipe.hpp"
#include "test_support/allocation_counter.hpp"

namespace {

void send_event(const test_fakes::Pipe& pipe, std::uint16_t type, std::uint16_t code,
                std::int32_t value) {
  input_event event{};
  event.type = type;
  event.code = code;
  event.value = value;
  pipe.write(std::string_view(reinterpret_cast<const char*>(&event), sizeof(event)));
}

// Two channels: a trigger 0..255 on ABS_Z and a stick -512..511 on ABS_RX.
constexpr std::array<drivers::EvdevAxis, 2> kAxes{{{ABS_Z, 0, 255}, {ABS_RX, -512, 511}}};

}  // namespace

TEST(EvdevPostureChannel, NormalisesEachAxisByItsRangeAndKeepsTheLastValue) {
  test_fakes::SteppedClock clock;
  test_fakes::Pipe pipe;
  drivers::EvdevPostureChannel channel(clock, kAxes);
  channel.adopt_fd(::dup(pipe.read_end));
  hal::PostureChannelReading reading;
  EXPECT_EQ(channel.poll(reading), hal::Status::would_block) << "no value known yet";

  send_event(pipe, EV_ABS, ABS_Z, 51);
  send_event(pipe, EV_SYN, SYN_REPORT, 0);
  ASSERT_EQ(channel.poll(reading), hal::Status::ok);
  EXPECT_EQ(reading.fresh_mask, 0b01u) << "only the axis that has reported";
  EXPECT_NEAR(reading.values[0], 0.2, 1e-12);
  EXPECT_EQ(reading.time_ns, clock.now_ns());

  send_event(pipe, EV_ABS, ABS_RX, 511);
  send_event(pipe, EV_ABS, ABS_X, 7);  // not configured: counted, ignored
  clock.advance_ns(10'000'000);
  ASSERT_EQ(channel.poll(reading), hal::Status::ok);
  EXPECT_EQ(reading.fresh_mask, 0b11u);
  EXPECT_NEAR(reading.values[0], 0.2, 1e-12) << "an evdev axis keeps its value until it changes";
  EXPECT_NEAR(reading.values[1], 1.0, 1e-12);

  // Nothing new: still fresh (the device is there), at the new time.
  clock.advance_ns(10'000'000);
  ASSERT_EQ(channel.poll(reading), hal::Status::ok);
  EXPECT_EQ(reading.time_ns, clock.now_ns());
  EXPECT_EQ(channel.counters().axis_events, 2u);
  EXPECT_EQ(channel.counters().other_events, 2u);  // ABS_X and the SYN_REPORT
}

TEST(EvdevPostureChannel, PassesOutOfRangeValuesOnForTheControllerToCount) {
  test_fakes::SteppedClock clock;
  test_fakes::Pipe pipe;
  drivers::EvdevPostureChannel channel(clock, kAxes);
  channel.adopt_fd(::dup(pipe.read_end));
  send_event(pipe, EV_ABS, ABS_Z, 300);  // beyond the range the device declared
  hal::PostureChannelReading reading;
  ASSERT_EQ(channel.poll(reading), hal::Status::ok);
  EXPECT_GT(reading.values[0], 1.0);
}

TEST(EvdevPostureChannel, AssemblesEventsSplitAcrossReads) {
  test_fakes::SteppedClock clock;
  test_fakes::Pipe pipe;
  drivers::EvdevPostureChannel channel(clock, kAxes);
  channel.adopt_fd(::dup(pipe.read_end));
  input_event event{};
  event.type = EV_ABS;
  event.code = ABS_RX;
  event.value = -512;
  const std::string_view bytes(reinterpret_cast<const char*>(&event), sizeof(event));
  pipe.write(bytes.substr(0, 5));
  hal::PostureChannelReading reading;
  EXPECT_EQ(channel.poll(reading), hal::Status::would_block);
  pipe.write(bytes.substr(5));
  ASSERT_EQ(channel.poll(reading), hal::Status::ok);
  EXPECT_EQ(reading.fresh_mask, 0b10u);
  EXPECT_NEAR(reading.values[1], 0.0, 1e-12);
  EXPECT_EQ(channel.counters().short_reads, 1u);
}

TEST(EvdevPostureChannel, ReportsTheDeviceGoneAndNeverAValueWithoutARange) {
  test_fakes::SteppedClock clock;
  test_fakes::Pipe pipe;
  const std::array<drivers::EvdevAxis, 1> no_range{{{ABS_Z, 0, 0}}};
  drivers::EvdevPostureChannel channel(clock, no_range);
  channel.adopt_fd(::dup(pipe.read_end));
  send_event(pipe, EV_ABS, ABS_Z, 3);
  hal::PostureChannelReading reading;
  ASSERT_EQ(channel.poll(reading), hal::Status::ok);
  EXPECT_TRUE(std::isnan(reading.values[0])) << "an empty range gives NaN, counted as bad";
  pipe.close_write();
  EXPECT_EQ(channel.poll(reading), hal::Status::closed);
}

TEST(EvdevPostureChannel, OpenNamesADeviceThatIsNotThere) {
  test_fakes::SteppedClock clock;
  drivers::EvdevPostureChannel channel(clock, kAxes);
  std::string error;
  EXPECT_EQ(channel.open("/nonexistent/event-joystick", error), hal::Status::io_error);
  EXPECT_NE(error.find("/nonexistent/event-joystick"), std::string::npos) << error;
}

TEST(EvdevPostureChannel, PollingAllocatesNothing) {
  test_fakes::SteppedClock clock;
  test_fakes::Pipe pipe;
  drivers::EvdevPostureChannel channel(clock, kAxes);
  channel.adopt_fd(::dup(pipe.read_end));
  for (int i = 0; i < 32; ++i) {
    send_event(pipe, EV_ABS, ABS_Z, i);
  }
  hal::PostureChannelReading reading;
  test_support::AllocationScope scope;
  for (int i = 0; i < 8; ++i) {
    (void)channel.poll(reading);
  }
  EXPECT_EQ(scope.allocations(), 0u);
  EXPECT_NEAR(reading.values[0], 31.0 / 255.0, 1e-12);
}
