hand_add_gtest(search_tests
  SOURCES
    annealing_schedule_test.cpp
    approach_space_test.cpp
    candidate_buffer_test.cpp
    stage1_planner_test.cpp
  LIBRARIES planner_search)
