// Text-line and evdev CommandInput backends fed through pipes.
#include <gtest/gtest.h>
#include <linux/input.h>
#include <unistd.h>

#include <string_view>

#include "drivers/linux/evdev_command_input.hpp"
#include "drivers/linux/text_command_input.hpp"
#include "fake_devices.hpp"
#include "test_pipe.hpp"
#include "test_support/allocation_counter.hpp"

using test_fakes::Pipe;

TEST(TextCommandInput, ParsesKnownWordsWithBlanks) {
  EXPECT_EQ(drivers::parse_command_line("close"), hal::UserCommand::close);
  EXPECT_EQ(drivers::parse_command_line("  open\r"), hal::UserCommand::open);
  EXPECT_EQ(drivers::parse_command_line("clear_fault"), hal::UserCommand::clear_fault);
  EXPECT_FALSE(drivers::parse_command_line("closed"));
  EXPECT_FALSE(drivers::parse_command_line(""));
}

TEST(TextCommandInput, ReadsLinesWithoutBlockingAndCountsBadOnes) {
  test_fakes::SteppedClock clock;
  Pipe pipe;
  drivers::TextCommandInput input(clock, pipe.read_end);
  hal::CommandEvent event;
  EXPECT_EQ(input.poll(event), hal::Status::would_block);
  pipe.write("close\nbogus\n");
  pipe.write(std::string(100, 'x') + "\nop");
  ASSERT_EQ(input.poll(event), hal::Status::ok);
  EXPECT_EQ(event.command, hal::UserCommand::close);
  EXPECT_EQ(event.time_ns, clock.now_ns());
  EXPECT_EQ(input.poll(event), hal::Status::would_block) << "'op' is not a line yet";
  pipe.write("en\r\n");
  ASSERT_EQ(input.poll(event), hal::Status::ok);
  EXPECT_EQ(event.command, hal::UserCommand::open);
  EXPECT_EQ(input.counters().unknown_lines, 1u);
  EXPECT_EQ(input.counters().overlong_lines, 1u);
  pipe.write("stop");
  pipe.close_write();
  ASSERT_EQ(input.poll(event), hal::Status::ok);
  EXPECT_EQ(event.command, hal::UserCommand::stop);
  EXPECT_EQ(input.poll(event), hal::Status::closed);
}

TEST(TextCommandInput, PollingAllocatesNothing) {
  test_fakes::SteppedClock clock;
  Pipe pipe;
  drivers::TextCommandInput input(clock, pipe.read_end);
  pipe.write("close\nopen\n");
  hal::CommandEvent event;
  test_support::AllocationScope scope;
  EXPECT_EQ(input.poll(event), hal::Status::ok);
  EXPECT_EQ(input.poll(event), hal::Status::ok);
  EXPECT_EQ(input.poll(event), hal::Status::would_block);
  EXPECT_EQ(scope.allocations(), 0u);
}

TEST(EvdevCommandInput, MapsKeyPressesThroughTheKeyMap) {
  test_fakes::SteppedClock clock;
  Pipe pipe;
  drivers::KeyMap map;
  map.add(KEY_F5, hal::UserCommand::close);
  map.add(KEY_F6, hal::UserCommand::open);
  drivers::EvdevCommandInput input(clock, map);
  input.adopt_fd(::dup(pipe.read_end));
  const auto send = [&pipe](std::uint16_t type, std::uint16_t code, std::int32_t value) {
    input_event event{};
    event.type = type;
    event.code = code;
    event.value = value;
    pipe.write(std::string_view(reinterpret_cast<const char*>(&event), sizeof(event)));
  };
  send(EV_KEY, KEY_F5, 1);
  send(EV_SYN, 0, 0);
  send(EV_KEY, KEY_F5, 0);  // release: ignored
  send(EV_KEY, KEY_A, 1);   // not mapped: counted
  send(EV_KEY, KEY_F6, 1);
  hal::CommandEvent event;
  ASSERT_EQ(input.poll(event), hal::Status::ok);
  EXPECT_EQ(event.command, hal::UserCommand::close);
  ASSERT_EQ(input.poll(event), hal::Status::ok);
  EXPECT_EQ(event.command, hal::UserCommand::open);
  EXPECT_EQ(input.poll(event), hal::Status::would_block);
  EXPECT_EQ(input.counters().key_presses, 3u);
  EXPECT_EQ(input.counters().unmapped_keys, 1u);
}

TEST(EvdevCommandInput, DefaultMapClosesOnSpace) {
  const drivers::KeyMap map = drivers::default_key_map();
  ASSERT_NE(map.find(KEY_SPACE), nullptr);
  EXPECT_EQ(map.find(KEY_SPACE)->command, hal::UserCommand::close);
  EXPECT_EQ(map.find(KEY_A), nullptr);
}
