// Scripted user commands appear when simulated time reaches them.
#include "sim/scripted_command_input.hpp"

#include <gtest/gtest.h>

#include "sim/simulated_clock.hpp"
#include "test_support/allocation_counter.hpp"

namespace {

TEST(ScriptedCommandInput, CommandsAppearInTimeOrderWhenTheirTimeComes) {
  sim::SimulatedClock clock;
  sim::ScriptedCommandInput input(clock, 8);
  ASSERT_TRUE(input.schedule(hal::UserCommand::open, 3000));
  ASSERT_TRUE(input.schedule(hal::UserCommand::close, 1000));
  hal::CommandEvent event;
  EXPECT_EQ(input.poll(event), hal::Status::would_block);
  clock.advance_to_ns(1000);
  ASSERT_EQ(input.poll(event), hal::Status::ok);
  EXPECT_EQ(event.command, hal::UserCommand::close);
  EXPECT_EQ(event.time_ns, 1000);
  EXPECT_EQ(input.poll(event), hal::Status::would_block);
  clock.advance_to_ns(5000);
  ASSERT_EQ(input.poll(event), hal::Status::ok);
  EXPECT_EQ(event.command, hal::UserCommand::open);
}

TEST(ScriptedCommandInput, FullScriptRefusesAndSchedulingAllocatesNothing) {
  sim::SimulatedClock clock;
  sim::ScriptedCommandInput input(clock, 2);
  test_support::AllocationScope scope;
  EXPECT_TRUE(input.schedule(hal::UserCommand::close, 10));
  EXPECT_TRUE(input.schedule(hal::UserCommand::open, 20));
  EXPECT_FALSE(input.schedule(hal::UserCommand::stop, 30));
  clock.advance_to_ns(15);
  hal::CommandEvent event;
  ASSERT_EQ(input.poll(event), hal::Status::ok);
  EXPECT_TRUE(input.schedule(hal::UserCommand::stop, 30)) << "the consumed slot is reused";
  EXPECT_EQ(scope.allocations(), 0u);
  EXPECT_EQ(input.pending(), 2u);
}

}  // namespace
