# The real drivers against the simulated devices, in lockstep.
hand_add_gtest(sim_integration_tests
  SOURCES
    barrett_driver_emulator_test.cpp
    barrett_over_cannelloni_test.cpp
    flock_driver_tracker_test.cpp
  LIBRARIES sim_devices drivers
  LABELS integration)

# handctl can-probe and handctl hand (firmware/can_bringup_tools.hpp) against
# the puck emulator: the bring-up tools' logic without a kernel CAN socket.
hand_add_gtest(can_bringup_tools_tests
  SOURCES can_bringup_tools_emulator_test.cpp
  LIBRARIES firmware sim_devices drivers
  LABELS integration)
