hand_add_gtest(search_tests
  SOURCES
    annealing_schedule_test.cpp
    approach_space_test.cpp
    candidate_buffer_test.cpp
    posture_wish_energy_test.cpp
    stage1_planner_test.cpp
  LIBRARIES planner_search)

if(TARGET planner_models AND TARGET planner_quality)
  hand_add_gtest(search_hand_tests
    SOURCES potential_quality_energy_test.cpp hand_legality_test.cpp hand_object_search_test.cpp
      finger_sweep_test.cpp
    LIBRARIES planner_search)
endif()

# Verdicts and energies of the stage-1 evaluation against values recorded
# before its speed-ups (issue 19). Rounding-level differences between
# compilers or targets (FMA contraction) could move a recorded trajectory,
# so it runs on the host only (label integration, not unit).
if(TARGET planner_models AND TARGET planner_quality)
  hand_add_gtest(search_stage1_golden_tests
    SOURCES stage1_evaluation_golden_test.cpp
    LIBRARIES planner_search
    LABELS integration
    TIMEOUT 300)
endif()

# Google Benchmark: stage-1 evaluations per second (primitive and mesh, 3-D
# and 6-D energy) and annealing convergence over the object set.
if(HAND_BUILD_BENCHMARKS AND TARGET planner_models AND TARGET planner_quality)
  add_executable(stage1_bench stage1_bench.cpp)
  set_target_properties(stage1_bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests/bin)
  target_link_libraries(stage1_bench PRIVATE planner_search benchmark::benchmark hand_warnings)
endif()
