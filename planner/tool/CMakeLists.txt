# grasp-tool: off-line planner tools (quality, plan, bench). It is the
# composition root of the planner for off-line use and owns its threads.
add_executable(grasp-tool main.cpp quality_command.cpp plan_command.cpp plan_report.cpp
  bench_command.cpp)
target_link_libraries(grasp-tool PRIVATE planner planner_report hand_cli nlohmann_json::nlohmann_json hand_warnings)
install(TARGETS grasp-tool RUNTIME DESTINATION bin COMPONENT tools)
