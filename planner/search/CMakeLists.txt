# planner_search: stage 1 of the planner, simulated annealing over eigengrasp
# amplitudes and an approach cone, producing candidate pre-grasps. The
# annealing core is generic; the real legality check and energy (hand models,
# collision world, potential quality) join when those parts are in the tree.
add_library(planner_search STATIC
  src/annealing_schedule.cpp
  src/approach_space.cpp
  src/candidate_buffer.cpp
  src/posture_wish_energy.cpp
  src/stage1_planner.cpp)
target_include_directories(planner_search PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(planner_search PUBLIC planner_core Eigen3::Eigen PRIVATE hand_warnings)
if(TARGET planner_models AND TARGET planner_quality)
  target_sources(planner_search PRIVATE
    src/posed_hand.cpp
    src/finger_sweep.cpp
    src/hand_legality.cpp
    src/potential_quality_energy.cpp
    src/hand_object_search.cpp
    src/stage1_bench.cpp)
  target_link_libraries(planner_search PUBLIC planner_models planner_quality)
endif()
