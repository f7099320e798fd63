hand_add_gtest(test_support_tests
  SOURCES allocation_counter_test.cpp
  LIBRARIES hal)
