hand_add_gtest(hal_tests
  SOURCES status_test.cpp
  LIBRARIES hal)
