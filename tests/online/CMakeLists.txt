hand_add_gtest(online_tests
  SOURCES approach_distance_test.cpp candidate_outbox_test.cpp solution_list_test.cpp
          online_planner_deterministic_test.cpp annealing_search_test.cpp
  LIBRARIES planner_online)
hand_add_gtest(online_threads_tests
  SOURCES online_planner_threads_test.cpp
  LIBRARIES planner_online Threads::Threads
  LABELS threads)
