hand_add_gtest(drivers_tests
  SOURCES posix_clock_test.cpp
          barrett_frame_codec_test.cpp
          barrett_hand_link_test.cpp
          barrett_hand_setup_test.cpp
          flock_parser_test.cpp
          flock_tracker_test.cpp
          command_input_test.cpp
          evdev_posture_channel_test.cpp
          device_parsers_allocation_test.cpp
          socketcan_bus_test.cpp
          termios_serial_port_test.cpp
  LIBRARIES drivers)

# Runs the real handctl binary against pseudo-terminals.
if(TARGET handctl)
  hand_add_gtest(handctl_tools_tests
    SOURCES handctl_tracker_echo_test.cpp
    LABELS integration)
  target_compile_definitions(handctl_tools_tests PRIVATE HANDCTL_PATH="$<TARGET_FILE:handctl>")
  add_dependencies(handctl_tools_tests handctl)
endif()

if(HAND_BUILD_BENCHMARKS)
  add_executable(drivers_bench drivers_bench.cpp)
  set_target_properties(drivers_bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests/bin)
  target_link_libraries(drivers_bench PRIVATE drivers benchmark::benchmark hand_warnings)
  # Smoke run (not a timing gate): the benchmarks execute and exit 0.
  add_test(NAME drivers_bench_smoke COMMAND drivers_bench --benchmark_min_time=0.01)
  set_tests_properties(drivers_bench_smoke PROPERTIES LABELS bench TIMEOUT 120)
endif()
