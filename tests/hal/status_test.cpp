#include "hal/status.hpp"

#include <gtest/gtest.h>

#include "hal/command_input.hpp"

TEST(Status, EveryCodeHasAName) {
  for (int code = 0; code <= static_cast<int>(hal::Status::bus_off); ++code) {
    EXPECT_NE(hal::to_string(static_cast<hal::Status>(code)), "unknown") << code;
  }
}

TEST(UserCommand, EveryCommandHasAName) {
  for (int code = 0; code <= static_cast<int>(hal::UserCommand::shutdown); ++code) {
    EXPECT_NE(hal::to_string(static_cast<hal::UserCommand>(code)), "unknown") << code;
  }
}
