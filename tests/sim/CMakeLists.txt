hand_add_gtest(sim_tests
  SOURCES
    allocation_free_steps_test.cpp
    barrett_hand_emulator_test.cpp
    cannelloni_udp_can_bus_test.cpp
    flock_tracker_simulator_test.cpp
    scripted_command_input_test.cpp
    serial_transports_test.cpp
    simulated_clock_test.cpp
    virtual_can_bus_test.cpp
  LIBRARIES sim drivers)

hand_add_gtest(sim_threads_tests
  SOURCES
    simulated_clock_threads_test.cpp
    virtual_can_bus_threads_test.cpp
  LIBRARIES sim Threads::Threads
  LABELS threads)
