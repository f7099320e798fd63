// The "x,y,z" direction both tools take (--approach-from).
#include "planner/core/direction_text.hpp"

#include <gtest/gtest.h>

namespace {

TEST(DirectionText, ParsesThreeNumbersIntoAUnitDirection) {
  const std::optional<planner::Vector3> direction = planner::parse_direction_text("0,-3,4");
  ASSERT_TRUE(direction.has_value());
  EXPECT_NEAR(direction->x(), 0.0, 1e-15);
  EXPECT_NEAR(direction->y(), -0.6, 1e-15);
  EXPECT_NEAR(direction->z(), 0.8, 1e-15);
  EXPECT_TRUE(planner::parse_direction_text("1e-3, 0, 0").has_value());
}

TEST(DirectionText, RefusesEverythingElse) {
  for (const char* text : {"", "1,0", "1,0,0,", "1,0,0x", "1;0;0", "0,0,0", "nan,0,1", "inf,0,0",
                           "1,0,0 extra", "a,b,c"}) {
    EXPECT_FALSE(planner::parse_direction_text(text).has_value()) << "'" << text << "'";
  }
  EXPECT_FALSE(planner::parse_direction_text(nullptr).has_value());
}

}  // namespace
