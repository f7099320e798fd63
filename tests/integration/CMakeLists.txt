# The real drivers against the simulated devices, in lockstep.
hand_add_gtest(sim_integration_tests
  SOURCES
    barrett_driver_emulator_test.cpp
    barrett_over_cannelloni_test.cpp
    flock_driver_tracker_test.cpp
  LIBRARIES sim drivers
  LABELS integration)
