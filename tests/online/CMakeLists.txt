hand_add_gtest(online_tests
  SOURCES approach_distance_test.cpp candidate_outbox_test.cpp solution_list_test.cpp
          online_planner_deterministic_test.cpp annealing_search_test.cpp
          user_approach_test.cpp energy_space_effect_test.cpp target_generation_test.cpp
          grasp_refinement_test.cpp hold_check_test.cpp
  LIBRARIES planner_online)
# Minutes under qemu: integration, host only.
hand_add_gtest(thin_part_solutions_tests
  SOURCES thin_part_solutions_test.cpp
  LIBRARIES planner_online
  LABELS integration
  TIMEOUT 300)
hand_add_gtest(online_threads_tests
  SOURCES online_planner_threads_test.cpp idle_search_threads_test.cpp
  LIBRARIES planner_online Threads::Threads
  LABELS threads)

# Issue-6 tool (not a test): where the bench approaches start.
add_executable(approach_diagnostic approach_diagnostic.cpp)
set_target_properties(approach_diagnostic PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests/bin)
target_link_libraries(approach_diagnostic PRIVATE planner_online hand_warnings)

# Issue-6 tool (not a test): time to first solution per object x direction.
add_executable(ttfs_diagnostic ttfs_diagnostic.cpp)
set_target_properties(ttfs_diagnostic PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests/bin)
target_link_libraries(ttfs_diagnostic PRIVATE planner_online hand_warnings Threads::Threads)

# Issue-6 tool (not a test): why one approach's closings are rejected.
add_executable(closing_diagnostic closing_diagnostic.cpp)
set_target_properties(closing_diagnostic PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests/bin)
target_link_libraries(closing_diagnostic PRIVATE planner_online hand_warnings)

# Issue-15 tool (not a test): every planner solution on thin-part solids
# against the analytic oracle.
add_executable(thin_part_planner_diagnostic thin_part_planner_diagnostic.cpp)
set_target_properties(thin_part_planner_diagnostic PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests/bin)
target_link_libraries(thin_part_planner_diagnostic PRIVATE planner_online hand_test_support hand_warnings)

# Issue-15 tool (not a test): the validity check's rejections on the
# built-in objects against containment and the obstacles' exact depth.
add_executable(validity_diagnostic validity_diagnostic.cpp)
set_target_properties(validity_diagnostic PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests/bin)
target_link_libraries(validity_diagnostic PRIVATE planner_online hand_warnings)

# Issue-15 tool (not a test): which solutions of random user approaches
# hold the lift test, with the features that might predict it.
add_executable(hold_diagnostic hold_diagnostic.cpp)
set_target_properties(hold_diagnostic PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests/bin)
target_link_libraries(hold_diagnostic PRIVATE planner_online hand_warnings Threads::Threads)
