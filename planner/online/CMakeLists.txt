# planner_online: the on-line planner (paper §2-3): the data it exchanges with
# the RT loop (solution_snapshot.hpp), the stage-1/stage-2 pipeline with its
# lock-free hand-offs, solution ranking, the executor interface, the adapters
# of the real stages and the assembly for one hand and one object.
add_library(planner_online STATIC
  src/annealing_search.cpp
  src/approach_distance.cpp
  src/candidate_outbox.cpp
  src/closing_grasp_tester.cpp
  src/online_grasp_planner.cpp
  src/online_planner.cpp
  src/posture_wish.cpp
  src/solution_list.cpp
  src/stage2_bench.cpp
  src/user_success_bench.cpp)
target_include_directories(planner_online PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(planner_online
  PUBLIC planner_core planner_models planner_search planner_closing Boost::headers
  PRIVATE hand_warnings)
