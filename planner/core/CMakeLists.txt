# planner_core: frame conventions and small math shared by every planner part.
add_library(planner_core STATIC src/pose.cpp src/direction_text.cpp)
target_include_directories(planner_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(planner_core PUBLIC Eigen3::Eigen PRIVATE hand_warnings)
