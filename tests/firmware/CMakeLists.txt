hand_add_gtest(latest_value_box_tests
  SOURCES latest_value_box_test.cpp
  LIBRARIES planner_core)

hand_add_gtest(latest_value_box_threads_tests
  SOURCES latest_value_box_threads_test.cpp
  LIBRARIES planner_core Threads::Threads
  LABELS threads)
