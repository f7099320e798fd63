# Grasp quality: contact models, fast vs Qhull epsilon, closure, the JSON
# reader and the grasp-tool quality command; benchmarks (not ctest tests).
hand_add_gtest(quality_tests
  SOURCES contact_wrenches_test.cpp analytic_epsilon_test.cpp
          quality_properties_test.cpp degenerate_input_test.cpp allocation_test.cpp
          contacts_json_test.cpp linf_gws_test.cpp nonnegative_least_squares_test.cpp
  LIBRARIES planner_quality
  LABELS unit)

# Thousands of fast-vs-Qhull cross-checks: seconds on the host, minutes under
# qemu, so they run on the host only (label integration, not unit).
hand_add_gtest(quality_crosscheck_tests
  SOURCES fast_vs_qhull_test.cpp qhull_epsilon_only_test.cpp
  LIBRARIES planner_quality
  LABELS integration)

# The command itself: a good file prints the four fields, a bad one exits 2
# naming the field.
# The script runs grasp-tool itself, so ctest's emulator (qemu-user for a
# cross build) is not applied: pass it in front of the binary.
set(quality_cli ${CMAKE_CURRENT_SOURCE_DIR}/run_grasp_tool.sh)
set(grasp_tool ${CMAKE_CROSSCOMPILING_EMULATOR} $<TARGET_FILE:grasp-tool>)
set(quality_data ${CMAKE_CURRENT_SOURCE_DIR}/data)
add_test(NAME quality.cli_good_file
         COMMAND ${quality_cli} 0 "\"force_closure\":true" ${grasp_tool} quality
                 --contacts ${quality_data}/tetrahedral_grasp.json)
# L-infinity on 4 edges per contact (5^4 = 625 sum points) keeps Qhull quick.
foreach(method fast qhull)
  add_test(NAME quality.cli_linf_${method}
           COMMAND ${quality_cli} 0 "\"epsilon\":0.97194231349" ${grasp_tool} quality
                   --contacts ${quality_data}/tetrahedral_grasp_4_edges.json --method ${method}
                   --gws linf)
endforeach()
add_test(NAME quality.cli_bad_file
         COMMAND ${quality_cli} 2 "1].normal: must be a unit vector"
                 ${grasp_tool} quality --contacts ${quality_data}/bad_normal.json)
add_test(NAME quality.cli_bad_option
         COMMAND ${quality_cli} 2 "--method: must be fast or qhull, not .slow." ${grasp_tool}
                 quality --contacts ${quality_data}/tetrahedral_grasp.json --method slow)
set_tests_properties(quality.cli_good_file quality.cli_linf_fast quality.cli_linf_qhull quality.cli_bad_file
                     quality.cli_bad_option PROPERTIES LABELS unit TIMEOUT 30)

if(HAND_BUILD_BENCHMARKS)
  add_executable(epsilon_bench epsilon_bench.cpp)
  set_target_properties(epsilon_bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests/bin)
  target_link_libraries(epsilon_bench PRIVATE planner_quality benchmark::benchmark hand_warnings)
  # Smoke run only (labelled bench): proves the binary works, not a timing.
  add_test(NAME quality.epsilon_bench_smoke
           COMMAND epsilon_bench --benchmark_filter=BM_EpsilonFast/4 --benchmark_min_time=0.01)
  set_tests_properties(quality.epsilon_bench_smoke PROPERTIES LABELS bench TIMEOUT 60)
endif()
