# planner/core: the small shared pieces (text forms of values).
hand_add_gtest(core_tests
  SOURCES direction_text_test.cpp
  LIBRARIES planner_core
  LABELS unit)
