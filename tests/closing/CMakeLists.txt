hand_add_gtest(closing_tests
  SOURCES hand_closer_test.cpp link_surface_samples_test.cpp posture_validity_test.cpp
    weight_support_test.cpp
  LIBRARIES planner_closing
  TIMEOUT 300)
# The closer's shipped steps against a fine-step reference on thin parts
# (about 10 s on the host; integration, so not run under qemu).
hand_add_gtest(closing_reference_tests
  SOURCES closing_reference_test.cpp
  LIBRARIES planner_closing
  LABELS integration
  TIMEOUT 300)
hand_add_gtest(lift_tests
  SOURCES lift_test_test.cpp lift_test_early_stop_test.cpp lift_contact_surface_test.cpp
    lift_drive_test.cpp
  LIBRARIES planner_closing
  TIMEOUT 300)

# Google Benchmark: closing checks per second (Barrett vs the object set),
# force closure per material, time to first solution of the threaded planner.
if(HAND_BUILD_BENCHMARKS)
  add_executable(closing_bench closing_bench.cpp)
  set_target_properties(closing_bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests/bin)
  target_link_libraries(closing_bench PRIVATE planner_online benchmark::benchmark Threads::Threads hand_warnings)
  # The third-party BH8-282 comparison reads ../shared/models in place.
  target_compile_definitions(closing_bench PRIVATE HAND_SHARED_DIR="${HAND_SHARED_DIR}")
endif()

# Not a test: per-grasp lift-test breakdown for diagnosing acceptance (issue 6).
add_executable(lift_diagnostic lift_diagnostic.cpp)
set_target_properties(lift_diagnostic PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests/bin)
target_link_libraries(lift_diagnostic PRIVATE planner_online hand_warnings)

# Not a test: how deep links reach into thin parts (rings, plates, cups) at the
# start, after the approach and at the end of random closings (issue 15).
add_executable(thin_part_diagnostic thin_part_diagnostic.cpp)
set_target_properties(thin_part_diagnostic PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests/bin)
target_link_libraries(thin_part_diagnostic PRIVATE planner_closing hand_test_support hand_warnings)

# Not a test: every closing verdict of a fixed candidate set and closings per
# CPU second, to compare two builds of the closer (issue 19).
add_executable(closing_verdicts closing_verdicts.cpp)
set_target_properties(closing_verdicts PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests/bin)
target_link_libraries(closing_verdicts PRIVATE planner_online hand_warnings)

# The third-party BH8-282 mesh hand (../shared/models) against ours from the
# same stage-1 candidates (issue 19): needs planner_online's collect_pregrasps.
# About 12 s on the host: integration, so not run under qemu.
hand_add_gtest(third_party_closing_tests
  SOURCES third_party_closing_test.cpp
  LIBRARIES planner_online
  LABELS integration
  TIMEOUT 600)
