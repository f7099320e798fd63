hand_add_gtest(drivers_tests
  SOURCES posix_clock_test.cpp
  LIBRARIES drivers)
