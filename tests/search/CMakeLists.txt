hand_add_gtest(search_tests
  SOURCES
    annealing_schedule_test.cpp
    approach_space_test.cpp
    candidate_buffer_test.cpp
    stage1_planner_test.cpp
  LIBRARIES planner_search)

if(TARGET planner_models AND TARGET planner_quality)
  hand_add_gtest(search_hand_tests
    SOURCES potential_quality_energy_test.cpp hand_legality_test.cpp hand_object_search_test.cpp
    LIBRARIES planner_search)
endif()
