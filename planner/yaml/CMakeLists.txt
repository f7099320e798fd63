# planner_yaml: the one checked YAML reader of the project (handctl's
# configuration, handsim's scenarios, hand descriptions): typed getters with
# ranges, unknown-key checks, the one pose syntax, one error format. It sits
# under planner/ so that every layer that reads YAML may use it.
add_library(planner_yaml STATIC src/yaml_error.cpp src/checked_yaml.cpp)
target_include_directories(planner_yaml PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(planner_yaml PUBLIC planner_core Eigen3::Eigen yaml-cpp PRIVATE hand_warnings)
