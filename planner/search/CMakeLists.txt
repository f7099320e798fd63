# planner_search: stage 1 of the planner, simulated annealing over eigengrasp
# amplitudes and an approach cone, producing candidate pre-grasps.
add_library(planner_search STATIC
  src/annealing_schedule.cpp
  src/approach_space.cpp
  src/candidate_buffer.cpp
  src/stage1_planner.cpp)
target_include_directories(planner_search PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(planner_search PUBLIC planner_core Eigen3::Eigen PRIVATE hand_warnings)
