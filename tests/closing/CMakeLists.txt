hand_add_gtest(closing_tests
  SOURCES hand_closer_test.cpp
  LIBRARIES planner_closing
  TIMEOUT 300)
