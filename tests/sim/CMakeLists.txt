hand_add_gtest(sim_tests
  SOURCES
    allocation_free_steps_test.cpp
    bad_input_survival_test.cpp
    barrett_hand_emulator_test.cpp
    barrett_motion_audit_test.cpp
    cannelloni_udp_can_bus_test.cpp
    flock_tracker_simulator_test.cpp
    scripted_command_input_test.cpp
    serial_transports_test.cpp
    simulated_clock_test.cpp
    uart_misread_test.cpp
    virtual_can_bus_test.cpp
  LIBRARIES sim_devices drivers)

hand_add_gtest(sim_threads_tests
  SOURCES
    simulated_clock_threads_test.cpp
    virtual_can_bus_threads_test.cpp
  LIBRARIES sim_devices Threads::Threads
  LABELS threads)

if(HAND_BUILD_BENCHMARKS)
  add_executable(sim_bench sim_bench.cpp)
  set_target_properties(sim_bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests/bin)
  target_link_libraries(sim_bench PRIVATE sim_devices drivers benchmark::benchmark hand_warnings)
  # Smoke run only (labelled bench): proves the binary works, not a timing.
  add_test(NAME sim.bench_smoke COMMAND sim_bench --benchmark_min_time=0.01)
  set_tests_properties(sim.bench_smoke PROPERTIES LABELS bench TIMEOUT 60)
endif()
